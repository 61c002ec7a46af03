# SPDX-License-Identifier: MIT
# The simulated crawler, two plugins from one folder (a Qt plugin exports one factory):
# "crawler", the kinematic model of core/, and "crawler-table", the paper's reward-table simulator.
crawlerlab_add_plugin(crawlerlab_crawler
  SOURCES
    crawler_environment.cpp
    crawler_environment.h
    crawler_plugin.cpp
    crawler_plugin.h
    plugin.json
  INSTALL)

# The reward table is a grid world: the sdk's grid-world environment, as the gridworld plugin uses it, with a
# crawler drawn from core's kinematics (the joints of the grid state, the body moved by the reward).
crawlerlab_add_plugin(crawlerlab_crawler_table
  SOURCES
    crawler_table_plugin.cpp
    crawler_table_plugin.h
    crawler_table.json
    table_crawler_environment.cpp
    table_crawler_environment.h
  LIBS crawlerlab_gridworld_environment
  INSTALL)
