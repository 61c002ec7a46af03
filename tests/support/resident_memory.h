// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The soaks' memory figure: this process's resident size (VmRSS of /proc/self/status), in kB; -1 if unread.
#include <fstream>
#include <string>

namespace crawlerlab::testing {

inline long residentKb() {
    std::ifstream status("/proc/self/status");
    std::string key;
    long kb = -1;
    while (status >> key) {
        if (key == "VmRSS:") {
            status >> kb;
            break;
        }
        status.ignore(1 << 12, '\n');
    }
    return kb;
}

}  // namespace crawlerlab::testing
