// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's gait from its own tables, computed one way for every user: the GUI's robot panel and
// `crawlerlab-cli robot get` (from the tables downloaded over the link) and the virtual crawler's report
// (from the firmware's RAM in simulation). And the best gait of a world, from the planner, to compare it with.
#include "core/compact_learning.h"
#include "core/policy_cycle.h"

namespace crawlerlab {
namespace core {

/**
 * pi(s) of Algorithm 1 from the robot's tables: the greedy actions (ties kept, bestActions()) of
 * R(s,a) + gamma V(delta(s,a)) on the robot's grid with blocked joint limits. `rewards` are encoder counts
 * (states * 4), `values` V (states; Q16.16 as floats), `policy` gets states masks.
 */
void robotGreedyPolicy(const CompactGrid& grid, const int16_t* rewards, const Value* values, Value gamma,
                       ActionMask* policy);

/** pi(s) of Q-learning from the robot's Q table (states * 4, any scale): the greedy actions of Q(s, .). */
void robotGreedyPolicyFromQ(const CompactGrid& grid, const Value* q, ActionMask* policy);

/** Caller-owned storage for bestGait(), each for the world's states (`next` and `reward` states * 4). */
struct BestGaitScratch {
    Value* first;
    Value* second;
    StateId* next;
    Value* reward;
    ActionMask* policy;
};

/**
 * The best gait of `world` for `gamma`: the cycle that the planner's greedy policy, solved to theta 1e-6,
 * reaches from the world's start, with the world's rewards.
 */
PolicyCycle bestGait(const GridWorld& world, Value gamma, const BestGaitScratch& scratch);

/** Whether a cycle pays the best gait's average (to a relative 1e-4, the float noise of its sum). */
bool isBestGait(const PolicyCycle& cycle, const PolicyCycle& best);

}  // namespace core
}  // namespace crawlerlab
