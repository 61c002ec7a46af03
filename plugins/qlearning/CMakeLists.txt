# SPDX-License-Identifier: MIT
crawlerlab_add_plugin(crawlerlab_qlearning
  SOURCES
    q_learning_agent.cpp
    q_learning_agent.h
    q_learning_plugin.cpp
    q_learning_plugin.h
    plugin.json
  INSTALL)
