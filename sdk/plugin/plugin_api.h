// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The versions every plugin is checked against before it is loaded. The IIDs
// name the C++ interfaces (bump them on any change of environment.h or
// agent.h); the API version is what a plugin's plugin.json declares, so the
// registry can refuse a stale plugin from its metadata alone, without running
// any of its code.

/** The plugin API version; a plugin.json carries it as "apiVersion". */
#define CRAWLERLAB_PLUGIN_API_VERSION 1

#define CRAWLERLAB_ENVIRONMENT_PLUGIN_IID "org.crawlerlab.EnvironmentPlugin/1.1"
#define CRAWLERLAB_AGENT_PLUGIN_IID "org.crawlerlab.AgentPlugin/1.1"

/*
 * A plugin.json (next to the plugin's sources, named in Q_PLUGIN_METADATA):
 *
 *   { "apiVersion": 1, "id": "qlearning", "kind": "agent", "name": "Q-learning", "version": "1.0.0" }
 *
 * "kind" is "agent" or "environment" and must match the interface the IID names.
 */
