# SPDX-License-Identifier: MIT
crawlerlab_add_plugin(crawlerlab_gridworld
  SOURCES
    gridworld_environment.cpp
    gridworld_environment.h
    gridworld_plugin.cpp
    gridworld_plugin.h
    plugin.json
  INSTALL)
