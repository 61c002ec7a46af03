// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/policy_cycle.h"

namespace crawlerlab {
namespace core {

namespace {
StateId follow(const DeterministicModel& m, const ActionMask* policy, StateId s) {
    const int a = firstAction(policy[s] & modelActions(m, s));
    return a < 0 ? kNoState : m.next[s * kActionCount + a];
}
}  // namespace

PolicyCycle findPolicyCycle(const DeterministicModel& m, const ActionMask* policy, StateId from) {
    PolicyCycle none = {false, kNoState, 0, 0, 0, 0};
    if (from < 0 || from >= m.states) return none;

    // Brent: the hare runs ahead in windows of doubling size; when it meets the
    // tortoise, the window it ran in is the cycle length.
    int32_t power = 1, length = 1;
    StateId tortoise = from;
    StateId hare = follow(m, policy, from);
    while (hare != tortoise) {
        if (hare == kNoState) return none;
        if (power == length) {
            tortoise = hare;
            power *= 2;
            length = 0;
        }
        hare = follow(m, policy, hare);
        ++length;
    }
    // The lead-in: start one pointer `length` steps ahead and walk both until they meet.
    tortoise = hare = from;
    for (int32_t i = 0; i < length; ++i) hare = follow(m, policy, hare);
    int32_t leadIn = 0;
    while (tortoise != hare) {
        tortoise = follow(m, policy, tortoise);
        hare = follow(m, policy, hare);
        ++leadIn;
    }
    PolicyCycle cycle = {true, tortoise, leadIn, length, 0, 0};
    StateId s = tortoise;
    for (int32_t i = 0; i < length; ++i) {
        const int a = firstAction(policy[s] & modelActions(m, s));
        cycle.totalReward += m.reward[s * kActionCount + a];
        s = m.next[s * kActionCount + a];
    }
    cycle.averageReward = cycle.totalReward / static_cast<Value>(length);
    return cycle;
}

int32_t listPolicyCycle(const DeterministicModel& m, const ActionMask* policy, const PolicyCycle& cycle,
                        StateId* states, uint8_t* actions, int32_t capacity) {
    if (!cycle.found) return 0;
    StateId s = cycle.entry;
    int32_t n = 0;
    for (; n < cycle.length && n < capacity; ++n) {
        const int a = firstAction(policy[s] & modelActions(m, s));
        states[n] = s;
        actions[n] = static_cast<uint8_t>(a);
        s = m.next[s * kActionCount + a];
    }
    return n;
}

PolicyCycle greedyCycleIn(const DeterministicModel& belief, const Value* values, Value gamma,
                          const DeterministicModel& truth, StateId from, ActionMask* policy) {
    for (StateId s = 0; s < belief.states; ++s) policy[s] = modelGreedyActions(belief, values, gamma, s);
    return findPolicyCycle(truth, policy, from);
}

}  // namespace core
}  // namespace crawlerlab
