// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <stdint.h>

namespace crawlerlab {
namespace firmware {

/** What a poll of the joints found (firmware/app/joints.h). */
enum class MoveProgress : uint8_t {
    Moving,  ///< a move is under way, or nothing happened
    Done,    ///< the move started last has ended at its goal
    Fault    ///< the move (or the servos while idle) failed; the joints recover on their own
};

}  // namespace firmware
}  // namespace crawlerlab
