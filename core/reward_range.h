// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The range of the rewards seen so far, the unit of the scale-free counter rule (core/exploration.h): its bonus
// and its optimistic initial reward are multiples of it, so one parameter set serves a world whatever its reward
// scale (the paper's flat surface pays +-1 a move, the CS188 crawler up to 8.7, the robot's encoder tens of
// counts). A template so that the host (float rewards) and the robot (int16 encoder counts) share it.
#include "core/types.h"

namespace crawlerlab {
namespace core {

template <typename T>
class RewardRangeOf {
public:
    RewardRangeOf() : lowest_(0), highest_(0) {}

    void reset() { lowest_ = highest_ = 0; }

    /**
     * Widens the range by one observed reward; true when the unit changed. The range always holds 0
     * (Algorithm 1's belief about a pair never tried), so a first reward of 5 gives the range 0..5.
     */
    bool observe(T reward) {
        if (!(reward < lowest_) && !(reward > highest_)) return false;  // also NaN: it widens nothing
        if (reward < lowest_) lowest_ = reward;
        if (reward > highest_) highest_ = reward;
        return true;
    }

    /** Whether every reward so far was 0: the scale is then still unknown. */
    bool empty() const { return !(highest_ > lowest_); }

    /**
     * The unit: highest minus lowest reward seen, or 1 while the range is empty. While it is empty every known
     * reward is 0, so what the rule does depends only on its parameters, not on the unit's size: any fixed
     * placeholder keeps the rule scale-free as long as the first real unit replaces it consistently (the online
     * agent rescales V then, online_value_iteration.h).
     */
    T unit() const { return empty() ? T(1) : static_cast<T>(highest_ - lowest_); }

    T lowest() const { return lowest_; }
    T highest() const { return highest_; }

private:
    T lowest_, highest_;
};

typedef RewardRangeOf<Value> RewardRange;

}  // namespace core
}  // namespace crawlerlab
