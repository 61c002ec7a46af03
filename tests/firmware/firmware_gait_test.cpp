// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The real ELF in simavr as `crawlerlab-vcrawler --report` measures it (docs/performance.md, "Time to the gait"):
// when the robot's own greedy cycle, computed from its R and V in the simulated RAM, pays nearly the best gait's
// average on the true surface, for the counter rule against the paper's epsilon-greedy. Step counts, not wall
// times.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "firmware/sim/gait_watch.h"
#include "firmware/sim/virtual_crawler.h"
#include "firmware_test_support.h"

using crawlerlab::firmware::GaitWatch;
using crawlerlab::firmware::VirtualCrawler;
using crawlerlab::firmware::VirtualCrawlerOptions;
namespace proto = crawlerlab::core::protocol;

namespace {

VirtualCrawlerOptions walking(proto::Exploration rule, uint32_t seed) {
    VirtualCrawlerOptions o;
    o.elf = CRAWLERLAB_FIRMWARE_ELF;
    o.autostart = true;
    o.resetLearning = true;
    o.noiseSeed = seed;
    o.robotSeed = seed;
    o.robotExploration = static_cast<int>(rule);
    return o;
}

/** The step from which the greedy cycle pays >= 90 % of the best to the end of `seconds`; 100000: never. */
int64_t nearStep(proto::Exploration rule, uint32_t seed, double seconds,
                 proto::Algorithm algorithm = proto::Algorithm::ValueIteration) {
    VirtualCrawler crawler;
    std::string error;
    VirtualCrawlerOptions o = walking(rule, seed);
    o.robotAlgorithm = static_cast<int>(algorithm);
    EXPECT_TRUE(crawler.start(o, error)) << error;
    GaitWatch gait(crawler, o);
    EXPECT_TRUE(gait.ok());
    EXPECT_TRUE(crawler.run(seconds));
    EXPECT_GT(gait.steps(), 200u);
    return gait.nearStep() >= 0 ? gait.nearStep() : 100000;
}

int64_t median(std::vector<int64_t> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

TEST(VirtualCrawlerGait, TheCounterRuleHasANearlyBestGaitSoonerThanEpsilonGreedy) {
    // Carpet, the wheel's slip on (the default), seeds 1-5 of the 20 in docs/performance.md, 40 s each.
    std::vector<int64_t> counter, epsilon;
    for (uint32_t seed = 1; seed <= 5; ++seed) {
        counter.push_back(nearStep(proto::Exploration::Counter, seed, 40));
        epsilon.push_back(nearStep(proto::Exploration::EpsilonGreedy, seed, 40));
    }
    std::printf("steps to >= 90 %% of the best gait, median of 5: counter %lld, epsilon-greedy %lld\n",
                static_cast<long long>(median(counter)), static_cast<long long>(median(epsilon)));
    EXPECT_LE(median(counter), 100) << "about 70 in docs/performance.md";
    for (int64_t s : counter) EXPECT_LT(s, 100000) << "every seed gets there";
    EXPECT_LT(median(counter), median(epsilon));
}

TEST(VirtualCrawlerGait, ExerciseSixValueIterationFindsTheGaitWhileQLearningIsStillExploring) {
    // docs/exercises.md, exercise 6: both on-board algorithms with the robot's default exploration (the counter
    // rule) on carpet, seeds 1-3 of experiments/onboard_algorithms.py's 10, 40 s (about 260 moves) each.
    // Value iteration backs every count up through its model after each move; Q-learning moves one value one
    // step per move, so within the same moves it has no gait near the best yet.
    std::vector<int64_t> vi, q;
    for (uint32_t seed = 1; seed <= 3; ++seed) {
        vi.push_back(nearStep(proto::Exploration::Counter, seed, 40, proto::Algorithm::ValueIteration));
        q.push_back(nearStep(proto::Exploration::Counter, seed, 40, proto::Algorithm::QLearning));
    }
    std::printf("steps to >= 90 %% of the best gait, median of 3: value iteration %lld, Q-learning %lld\n",
                static_cast<long long>(median(vi)), static_cast<long long>(median(q)));
    EXPECT_LE(median(vi), 100) << "the exercise's expected outcome";
    EXPECT_GE(median(q), 200) << "the exercise's expected outcome: not before 200 moves, if at all";
}
