<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- SPDX-FileCopyrightText: CrawlerLab developers -->
<!-- The file types CrawlerLab opens (shared-mime-info): world files (docs/world-format.md) and the workbench's
     sessions. Both are JSON; the double extension tells them apart, and a longer glob wins over *.json. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-crawlerlab-world+json">
    <comment>CrawlerLab world</comment>
    <comment xml:lang="de">CrawlerLab-Welt</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-json"/>
    <glob pattern="*.world.json"/>
  </mime-type>
  <mime-type type="application/x-crawlerlab-session+json">
    <comment>CrawlerLab session</comment>
    <comment xml:lang="de">CrawlerLab-Sitzung</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-json"/>
    <glob pattern="*.session.json"/>
  </mime-type>
</mime-info>
