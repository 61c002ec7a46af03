// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// A shared library with no Qt plugin metadata at all: what a stray .so in the plugin folder looks like.
extern "C" __attribute__((visibility("default"))) int crawlerlabNotAPlugin() {
    return 42;
}
