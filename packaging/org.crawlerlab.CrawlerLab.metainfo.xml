<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- SPDX-FileCopyrightText: CrawlerLab developers -->
<!-- AppStream metadata: what software centres show. `appstreamcli validate` checks it (scripts/package-test.sh). -->
<component type="desktop-application">
  <id>org.crawlerlab.CrawlerLab</id>
  <name>CrawlerLab</name>
  <summary>A reinforcement-learning lab around a crawling robot</summary>
  <summary xml:lang="de">Ein Labor für bestärkendes Lernen rund um einen Krabbelroboter</summary>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <developer_name>CrawlerLab developers</developer_name>
  <description>
    <p>
      CrawlerLab teaches value iteration and Q-learning in the classroom around the Crawler, a little robot
      with a two-joint arm that learns to crawl forward in a few seconds. The workbench shows the value table
      with the greedy policy and its cycle, the reward and world editor, learning curves and the robot itself.
    </p>
    <p>It also includes:</p>
    <ul>
      <li>grid worlds from the textbooks (Sutton and Barto, Russell and Norvig, the cliff, frozen lakes)</li>
      <li>a simulated crawler on several surfaces, and the real robot over its serial link</li>
      <li>crawlerlab-cli for batch runs and experiments over many seeds, with CSV and charts</li>
      <li>the robot's firmware, a virtual robot that runs it in a simulator, and flashing with avrdude</li>
      <li>an SDK and a template for students' own algorithm plugins</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.crawlerlab.CrawlerLab.desktop</launchable>
  <provides>
    <binary>crawlerlab</binary>
    <binary>crawlerlab-cli</binary>
    <binary>crawlerlab-vcrawler</binary>
    <mediatype>application/x-crawlerlab-world+json</mediatype>
    <mediatype>application/x-crawlerlab-session+json</mediatype>
  </provides>
  <categories>
    <category>Education</category>
    <category>ArtificialIntelligence</category>
  </categories>
  <keywords>
    <keyword>reinforcement learning</keyword>
    <keyword>value iteration</keyword>
    <keyword>Q-learning</keyword>
    <keyword>robot</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18">
      <description>
        <p>The first release: the workbench, the command line, the robot's firmware and the virtual robot.</p>
      </description>
    </release>
  </releases>
</component>
