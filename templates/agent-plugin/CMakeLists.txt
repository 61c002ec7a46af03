# SPDX-License-Identifier: MIT
# A CrawlerLab algorithm plugin built outside the CrawlerLab tree, against the
# installed SDK (docs/plugin-tutorial.md):
#
#   cmake -S my-plugin -B my-plugin/build -G Ninja -DCMAKE_PREFIX_PATH=$HOME/crawlerlab
#   cmake --build my-plugin/build
#   CRAWLERLAB_PLUGIN_PATH=my-plugin/build crawlerlab-cli plugins
cmake_minimum_required(VERSION 3.25)

# Replace this: your project's name (anything; it is not the plugin's id, which plugin.json holds).
project(ExpectedSarsaPlugin VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The installed SDK: CrawlerLab::sdk, CrawlerLab::core, Qt and crawlerlab_add_plugin().
find_package(CrawlerLab 0.1 REQUIRED)

# Replace this: the target name (the plugin file becomes lib<name>.so) and your source file. Keep
# plugin.json in SOURCES, so that a change to it rebuilds the plugin's metadata. INSTALL makes
# `cmake --install my-plugin/build` put the plugin into the plugin folder of the CrawlerLab found above, where
# its crawlerlab-cli and GUI find it by themselves (or copy it into ~/.local/share/crawlerlab/plugins).
crawlerlab_add_plugin(expected_sarsa_plugin
  SOURCES
    expected_sarsa_plugin.cpp
    plugin.json
  INSTALL)
