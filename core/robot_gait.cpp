// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/robot_gait.h"

#include "core/best_actions.h"
#include "core/value_iteration.h"

namespace crawlerlab {
namespace core {

void robotGreedyPolicy(const CompactGrid& grid, const int16_t* rewards, const Value* values, Value gamma,
                       ActionMask* policy) {
    for (uint16_t s = 0; s < grid.states(); ++s) {
        Value q[kActionCount] = {0, 0, 0, 0};
        ActionMask available = 0;
        for (int a = 0; a < kActionCount; ++a) {
            const int16_t next = compactNext(grid, s, a);
            if (next == kCompactNoState) continue;
            available |= actionBit(a);
            q[a] = static_cast<Value>(rewards[s * kActionCount + a]) + gamma * values[next];
        }
        policy[s] = bestActions(q, available);
    }
}

void robotGreedyPolicyFromQ(const CompactGrid& grid, const Value* q, ActionMask* policy) {
    for (uint16_t s = 0; s < grid.states(); ++s)
        policy[s] = bestActions(q + s * kActionCount, compactAvailable(grid, s));
}

PolicyCycle bestGait(const GridWorld& world, Value gamma, const BestGaitScratch& scratch) {
    PlannerOptions options;
    options.gamma = gamma;
    options.theta = 1e-6f;
    ValueIterationPlanner planner(world, options, scratch.first, scratch.second, nullptr);  // the robot's γ < 1
    planner.run();
    buildDeterministicModel(world, scratch.next, scratch.reward);
    const DeterministicModel truth = {stateCount(world), scratch.next, scratch.reward};
    return greedyCycleIn(truth, planner.values(), gamma, truth, world.start, scratch.policy);
}

bool isBestGait(const PolicyCycle& cycle, const PolicyCycle& best) {
    const Value target = best.averageReward;
    return cycle.found && best.found && cycle.averageReward >= target - 1e-4f * absValue(target);
}

}  // namespace core
}  // namespace crawlerlab
