// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/types.h"

namespace crawlerlab {
namespace core {

namespace {
const char* const kActionNames[kActionCount] = {"up", "down", "left", "right"};

bool sameText(const char* a, const char* b) {
    while (*a && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}
}  // namespace

int actionCount(ActionMask mask) {
    int n = 0;
    for (int a = 0; a < kActionCount; ++a) n += hasAction(mask, a) ? 1 : 0;
    return n;
}

int firstAction(ActionMask mask) {
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(mask, a)) return a;
    return -1;
}

const char* actionName(int action) {
    return action >= 0 && action < kActionCount ? kActionNames[action] : "none";
}

int actionFromName(const char* name) {
    for (int a = 0; a < kActionCount; ++a)
        if (sameText(name, kActionNames[a])) return a;
    return -1;
}

void perpendicularActions(int action, int out[2]) {
    if (action == Up || action == Down) {
        out[0] = Left;
        out[1] = Right;
    } else {
        out[0] = Up;
        out[1] = Down;
    }
}

}  // namespace core
}  // namespace crawlerlab
