// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A plugin runs inside crawlerlab-cli's process: a segmentation fault, an abort, an exit() or an endless loop in
// it would end or freeze the command without a word (a failed run even looked like a success when a plugin called
// exit(0)). The commands that run plugins therefore run in a child process while this one watches it over the
// shared board of plugin calls (sdk/plugin/plugin_call_board.h): when the child dies inside a plugin call, or a
// call does not return within the limit, it says which plugin, which function and which step, and exits 1.
// Anything else passes through unchanged: the child's exit code, and a signal that ended it (Ctrl-C, a closed
// pipe, a crash outside any plugin) ends this process the same way.
#include <QString>

namespace crawlerlab::cli {

/** The seconds a plugin call may take before the run is stopped: CRAWLERLAB_PLUGIN_TIMEOUT, or 300. */
int pluginCallTimeoutSeconds();
/** Whether CRAWLERLAB_PLUGIN_TIMEOUT is set to anything but a whole number of seconds from 1 to 86400. */
bool pluginCallTimeoutIsMistyped();

/**
 * Runs `command(argc, argv)` in a child process and returns its exit code, or 1 with a message when a plugin ended
 * or froze it. `prepareMessages` is called in this process before a message is made (the translations), and
 * `report` prints it. Without a way to share the board (no fork, no shared memory) the command runs here.
 */
int runWatchingPlugins(int argc, char** argv, int (*command)(int, char**), void (*prepareMessages)(int, char**),
                       void (*report)(const QString&));

}  // namespace crawlerlab::cli
