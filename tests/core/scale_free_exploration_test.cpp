// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The scale-free counter rule (core::ExplorationRule::RangeCounter): the reward range it measures in, its tie
// rule, its optimism and the rescaling at the first reward, and the claims of docs/performance.md ("Sample
// efficiency of exploration rules"): the 5x5 gaits within 66 steps at the median, every 9x13 gait within 1000,
// and the same step counts whatever the reward scale.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <vector>

#include "bench/exploration_setups.h"
#include "core/online_value_iteration.h"
#include "core/q_learning.h"
#include "core/reward_range.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeWorld;
namespace lab = crawlerlab::bench;

TEST(RewardRange, HoldsZeroAndWidensWithEveryNewExtreme) {
    RewardRange r;
    EXPECT_TRUE(r.empty());
    EXPECT_EQ(r.unit(), 1) << "the placeholder while every reward was 0";
    EXPECT_FALSE(r.observe(0));
    EXPECT_TRUE(r.observe(5));
    EXPECT_EQ(r.unit(), 5) << "0..5";
    EXPECT_FALSE(r.observe(3));
    EXPECT_TRUE(r.observe(-2));
    EXPECT_EQ(r.unit(), 7);
    EXPECT_FALSE(r.observe(0.0f / 0.0f)) << "NaN widens nothing";
    r.reset();
    EXPECT_TRUE(r.empty());
    RewardRangeOf<int32_t> counts;
    counts.observe(-32768);
    counts.observe(32767);
    EXPECT_EQ(counts.unit(), 65535) << "the robot's int16 counts in an int32 range do not overflow";
}

TEST(RepeatLast, KeepsThePreviousActionAmongTheTiedBestAndDrawsOtherwise) {
    const Value q[4] = {1, 1, 0, 1};
    Rng rng(4);
    for (int i = 0; i < 20; ++i) EXPECT_EQ(greedyAction(q, 0xF, rng, TieBreak::RepeatLast, Right), Right);
    // Not among the best: a random one of the tied best (up, down, right), every one of them in 200 draws.
    std::set<int> seen;
    for (int i = 0; i < 200; ++i) seen.insert(greedyAction(q, 0xF, rng, TieBreak::RepeatLast, Left));
    EXPECT_EQ(seen, (std::set<int>{Up, Down, Right}));
    const Value single[4] = {0, 2, 0, 0};
    EXPECT_EQ(greedyAction(single, 0xF, rng, TieBreak::RepeatLast, Up), Down) << "a single best action wins";
}

TEST(RangeCounter, UntriedPairsStartAtRhoTimesTheUnitAndVIsRescaledAtTheFirstReward) {
    // A row of three cells; moves right pay 4, left 0 (by hand: the unit becomes 4 at the first right move).
    auto w = makeWorld({"S.."});
    std::vector<StateId> next(3 * kActionCount);
    std::vector<Value> truth(next.size()), rewards(next.size()), values(3);
    std::vector<ActionMask> visited(3);
    std::vector<uint16_t> counts(next.size());
    buildDeterministicModel(w.world, next.data(), truth.data());
    OnlineValueIteration agent(3, next.data(), rewards.data(), values.data(), visited.data());
    OnlineValueIterationOptions o;
    o.gamma = 0.5f;
    o.exploration = rangeCounterExploration();
    agent.setOptions(o);
    agent.setExplorationStorage({counts.data(), nullptr});
    agent.reset();
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Right], 0.1f) << "rho times the placeholder unit 1";
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Left], 0) << "an action that does not exist stays 0";
    agent.learn(1, Left, 0);  // a zero reward: the range stays empty
    const std::vector<Value> before(values.begin(), values.end());
    EXPECT_FLOAT_EQ(rewards[1 * kActionCount + Right], 0.1f);
    agent.learn(1, Right, 4);  // the unit becomes 4: V x 4, untried pairs 0.4, then the sweep
    EXPECT_FLOAT_EQ(agent.explorer().rewardRange().unit(), 4);
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Right], 0.4f);
    EXPECT_FLOAT_EQ(rewards[2 * kActionCount + Left], 0.4f);
    EXPECT_FLOAT_EQ(rewards[1 * kActionCount + Right], 4) << "a tried pair keeps its reward";
    EXPECT_FLOAT_EQ(rewards[1 * kActionCount + Left], 0);
    // The sweep after the rescale, by hand from 4 x the V before (in place, states 0, 1, 2):
    const Value v0 = maxValue(0.4f + 0.5f * 4 * before[1], 0);
    const Value v1 = maxValue(0 + 0.5f * v0, 4 + 0.5f * 4 * before[2]);
    const Value v2 = 0.4f + 0.5f * v1;
    EXPECT_FLOAT_EQ(values[0], v0);
    EXPECT_FLOAT_EQ(values[1], v1);
    EXPECT_FLOAT_EQ(values[2], v2);
    agent.learn(0, Right, 8);  // the unit grows to 8: the untried pairs follow, V is not rescaled again
    EXPECT_FLOAT_EQ(rewards[2 * kActionCount + Left], 0.8f);
}

TEST(RangeCounter, QLearningStartsUntriedPairsAtTheDiscountedOptimism) {
    std::vector<Value> q(2 * kActionCount);
    std::vector<ActionMask> visited(2);
    std::vector<uint16_t> counts(q.size());
    QLearning agent(2, q.data(), visited.data());
    QLearningOptions o;
    o.alpha = 0.5f;
    o.gamma = 0.75f;
    o.exploration = rangeCounterExploration();
    agent.setOptions(o);
    agent.setExplorationStorage({counts.data(), nullptr});
    agent.reset();
    EXPECT_FLOAT_EQ(q[0], 0.4f) << "0.1 x 1 / (1 - 0.75)";
    Rng rng(1);
    agent.learn(0, Right, 2, 1, 0xF, false, rng);
    // Q x 2 first (0.8), the untried pairs 0.8, then Q(0,right) = 0.8 + 0.5 (2 + 0.75 x 0.8 - 0.8) = 1.7.
    EXPECT_FLOAT_EQ(q[1 * kActionCount + Up], 0.8f);
    EXPECT_FLOAT_EQ(q[0 * kActionCount + Right], 1.7f);
}

TEST(SampleEfficiency, ScaleFreeRuleFindsEvery5x5GaitWithin66StepsAtTheMedian) {
    // The goal of docs/performance.md on the reported seeds 1-100 (the parameters were tuned on 101-200).
    for (const lab::GaitProblem* w : lab::gaitProblems().fiveByFive()) {
        const lab::SampleEfficiency e =
            lab::measureSeeds([&](uint32_t seed) { return lab::onlineStepsToGait(*w, lab::bestOnlineRule(), seed); });
        std::printf("%s: median %.1f, p90 %d, worst %d\n", w->name.c_str(), e.median, e.percentile90, e.worst);
        EXPECT_EQ(e.withinWindow, 1.0) << w->name;
        EXPECT_GT(e.median, 0) << w->name;
        EXPECT_LE(e.median, 66) << w->name;
    }
}

TEST(SampleEfficiency, ScaleFreeRuleFindsEvery9x13GaitWithin1000Steps) {
    // Not within 66 (docs/performance.md says why); the documented medians are 200-340 steps.
    for (const lab::GaitProblem* w : lab::gaitProblems().nineByThirteen()) {
        const lab::SampleEfficiency e =
            lab::measureSeeds([&](uint32_t seed) { return lab::onlineStepsToGait(*w, lab::bestOnlineRule(), seed); });
        std::printf("%s: median %.1f, p90 %d, worst %d\n", w->name.c_str(), e.median, e.percentile90, e.worst);
        EXPECT_EQ(e.withinWindow, 1.0) << w->name;
        EXPECT_LE(e.median, 400) << w->name;
    }
}

TEST(SampleEfficiency, ScaleFreeRuleTakesTheSameStepsWhateverTheRewardScale) {
    // x 8 and x 1/8 are exact in binary floating point: every seed takes exactly the steps it takes at x 1.
    // x 10 and x 0.1 round every reward, yet on the paper's surfaces (rewards 0, +-1, +-2) still give every seed's
    // step count, and on the robot's carpet the same median and percentile.
    const OnlineValueIterationOptions rule = lab::bestOnlineRule();
    for (const char* name : {"flat", "rough", "carpet 5x5"}) {
        auto make = [&](float k) {
            return std::string(name) == "carpet 5x5"
                       ? lab::tabulatedCrawler(name, robotCrawler(5, 5, carpetSurface()), k)
                       : lab::paperSurface(name, std::string(name) == "rough" ? 2 : 1, k);
        };
        const auto one = make(1);
        std::vector<int> atOne;
        for (uint32_t seed = 1; seed <= 100; ++seed) atOne.push_back(lab::onlineStepsToGait(*one, rule, seed));
        for (float k : {8.0f, 0.125f, 10.0f, 0.1f}) {
            const auto scaled = make(k);
            std::vector<int> steps;
            for (uint32_t seed = 1; seed <= 100; ++seed) steps.push_back(lab::onlineStepsToGait(*scaled, rule, seed));
            const bool exact = k == 8.0f || k == 0.125f || std::string(name) != "carpet 5x5";
            if (exact) {
                EXPECT_EQ(steps, atOne) << name << " x " << k;
            } else {
                const lab::SampleEfficiency a = lab::summarise(atOne), b = lab::summarise(steps);
                EXPECT_EQ(a.median, b.median) << name << " x " << k;
                EXPECT_EQ(a.percentile90, b.percentile90) << name << " x " << k;
                EXPECT_EQ(a.withinWindow, b.withinWindow) << name << " x " << k;
            }
        }
    }
}

TEST(SampleEfficiency, ScaleFreeRuleRunsDifferFromSeedToSeed) {
    // RepeatLast keeps a stroke going but leaves the other ties to the seeded random numbers: the 100 runs are a
    // sample, not one run repeated (unlike the first-ties rule, exploration_rules_test.cpp).
    for (const lab::GaitProblem* w : {lab::gaitProblems().flat.get(), lab::gaitProblems().robotCarpet.get()}) {
        std::set<int> distinct;
        for (uint32_t seed = 1; seed <= 100; ++seed)
            distinct.insert(lab::onlineStepsToGait(*w, lab::bestOnlineRule(), seed));
        EXPECT_GE(distinct.size(), 5u) << w->name;
    }
}

TEST(SampleEfficiency, ScaleFreeRuleTriesANewPairOnAlmostEveryStepUntilTheGait) {
    // docs/performance.md's reason the 9x13 grids take longer: the steps follow the distinct pairs tried, and at
    // 9x13 the rule tries about half of the 424 pairs before its greedy cycle is the best (seeds 1-20 here).
    for (const lab::GaitProblem* w : {lab::gaitProblems().flat.get(), lab::gaitProblems().cs188.get()}) {
        OnlineValueIterationOptions o = lab::bestOnlineRule();
        o.gamma = w->gamma;
        std::vector<int> steps, tried;
        for (uint32_t seed = 1; seed <= 20; ++seed) {
            int pairs = 0;
            const int t =
                lab::onlineStepsToGaitIn(w->world, w->optimalAverage, o, seed, lab::kSampleEfficiencyWindow, &pairs);
            ASSERT_GT(t, 0) << w->name << " seed " << seed;
            EXPECT_LE(pairs, t) << "one new pair a step at most";
            steps.push_back(t);
            tried.push_back(pairs);
        }
        const lab::TrueModel truth(w->world);
        int available = 0;
        for (StateId s = 0; s < stateCount(w->world); ++s) available += actionCount(modelActions(truth.model, s));
        const double medianSteps = lab::summarise(steps).median, medianPairs = lab::summarise(tried).median;
        std::printf("%s: %d pairs, median steps %.1f, median pairs tried %.1f\n", w->name.c_str(), available,
                    medianSteps, medianPairs);
        EXPECT_GE(medianPairs, 0.9 * medianSteps) << w->name;
        EXPECT_GE(medianPairs, 0.4 * available) << w->name;
    }
}
