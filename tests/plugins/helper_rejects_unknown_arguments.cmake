# SPDX-License-Identifier: MIT
# Run with cmake -P: crawlerlab_add_plugin() must stop at an argument it does not know
# (a misspelt SOURCES would otherwise build a plugin without its sources).
include(${HELPER})
crawlerlab_add_plugin(misspelt SOURCE plugin.cpp)
message(FATAL_ERROR "crawlerlab_add_plugin accepted an unknown argument")
