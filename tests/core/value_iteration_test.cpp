// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <vector>

#include "core/policy_cycle.h"
#include "core/rng.h"
#include "core/value_iteration.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeFlat;
using crawlerlab::testing::makeWorld;
using crawlerlab::testing::OwnedWorld;

namespace {
struct Solved {
    std::vector<Value> a, b;
    std::vector<uint8_t> marks;
    StopReason stop;
    int32_t sweeps;
    const Value* values;
};

Solved solve(const GridWorld& w, Value gamma, SweepMode mode = SweepMode::Synchronous, int32_t maxSweeps = 100000) {
    Solved s;
    s.a.assign(stateCount(w), 0);
    s.b.assign(stateCount(w), 0);
    s.marks.assign(stateCount(w), 0);
    PlannerOptions o;
    o.gamma = gamma;
    o.mode = mode;
    o.maxSweeps = maxSweeps;
    ValueIterationPlanner planner(w, o, s.a.data(), s.b.data(), s.marks.data());
    s.stop = planner.run();
    s.sweeps = planner.sweeps();
    s.values = planner.values();
    return s;
}

PolicyCycle greedyCycle(const GridWorld& w, const Value* values, Value gamma) {
    std::vector<ActionMask> policy(stateCount(w));
    greedyPolicy(w, values, gamma, policy.data());
    std::vector<StateId> next(stateCount(w) * kActionCount);
    std::vector<Value> reward(next.size());
    buildDeterministicModel(w, next.data(), reward.data());
    const DeterministicModel m = {stateCount(w), next.data(), reward.data()};
    return findPolicyCycle(m, policy.data(), w.start);
}

// A random plain world: walls, terminals, rewards and arrivals drawn from a seed.
OwnedWorld randomPlainWorld(uint32_t seed, int rows, int cols, EdgeRule edges) {
    Rng rng(seed);
    std::vector<std::string> map(rows, std::string(cols, '.'));
    for (auto& row : map)
        for (char& c : row) {
            const uint32_t k = rng.below(10);
            c = k == 0 ? '#' : k == 1 ? 'T' : '.';
        }
    map[0][0] = 'S';
    OwnedWorld w = makeWorld(map, edges);
    for (Value& r : w.rewards) r = static_cast<Value>(rng.below(7)) - 3;
    w.arrive.assign(w.cells.size(), 0);
    for (Value& a : w.arrive) a = rng.below(4) == 0 ? static_cast<Value>(rng.below(5)) : 0;
    w.refresh();
    return w;
}
}  // namespace

TEST(ValueIteration, FastPathEqualsTheReferenceSweepOnRandomPlainWorlds) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        const EdgeRule edges = seed % 2 ? EdgeRule::Block : EdgeRule::Bounce;
        OwnedWorld w = randomPlainWorld(seed, 3 + seed % 7, 4 + seed % 5, edges);
        ASSERT_TRUE(isPlainDeterministic(w.world));
        const SweepConfig config = {0.9f, Backup::Optimal, nullptr};
        std::vector<Value> fast(w.cells.size(), 0), reference(w.cells.size(), 0);
        for (int k = 0; k < 15; ++k) {
            std::vector<Value> fastNext = fast, referenceNext = reference;
            const SweepStats a = sweep(w.world, config, fast.data(), fastNext.data());
            const SweepStats b = sweepReference(w.world, config, reference.data(), referenceNext.data());
            fast = fastNext;
            reference = referenceNext;
            ASSERT_EQ(fast, reference) << "seed " << seed << " sweep " << k;
            ASSERT_EQ(a.residual, b.residual);
            ASSERT_EQ(a.span, b.span);
        }
        // And in place, which must also agree sweep by sweep.
        for (int k = 0; k < 5; ++k) {
            sweep(w.world, config, fast.data(), fast.data());
            sweepReference(w.world, config, reference.data(), reference.data());
            ASSERT_EQ(fast, reference) << "in place, seed " << seed;
        }
    }
}

TEST(ValueIteration, VectorisedOpenGridSweepEqualsTheReferenceBitForBit) {
    // No walls, terminals or arrivals: synchronous sweeps take the vectorised interior path.
    for (uint32_t seed = 1; seed <= 12; ++seed) {
        const int rows = 3 + static_cast<int>(seed % 5), cols = 3 + static_cast<int>(seed * 7 % 23);
        OwnedWorld w = makeWorld(std::vector<std::string>(rows, std::string(cols, '.')),
                                 seed % 2 ? EdgeRule::Block : EdgeRule::Bounce);
        Rng rng(seed);
        for (Value& r : w.rewards) r = (static_cast<Value>(rng.below(2001)) - 1000) / 256;
        const SweepConfig config = {0.95f, Backup::Optimal, nullptr};
        std::vector<Value> a(w.cells.size(), 0), b = a, c = a, d = a;
        for (int k = 0; k < 12; ++k) {
            const SweepStats fast = sweep(w.world, config, a.data(), b.data());
            const SweepStats reference = sweepReference(w.world, config, c.data(), d.data());
            ASSERT_EQ(b, d) << "seed " << seed << " sweep " << k;
            ASSERT_EQ(fast.residual, reference.residual);
            ASSERT_EQ(fast.span, reference.span);
            ASSERT_EQ(fast.largest, reference.largest);
            ASSERT_EQ(fast.finite, reference.finite);
            a.swap(b);
            c.swap(d);
        }
    }
}

TEST(ValueIteration, ResidualAndSpanOfTheFirstSweepMatchAHandComputation) {
    // 1x3, block edges: R(0,right) = 2, R(1,left) = -1, R(1,right) = 4, R(2,left) = 0.
    auto w = makeWorld({"S.."});
    w.reward(0, 0, Right) = 2;
    w.reward(0, 1, Left) = -1;
    w.reward(0, 1, Right) = 4;
    std::vector<Value> v(3, 0), next(3, 0);
    const SweepStats s = sweep(w.world, {0.5f, Backup::Optimal, nullptr}, v.data(), next.data());
    EXPECT_EQ(next, (std::vector<Value>{2, 4, 0}));
    EXPECT_FLOAT_EQ(s.residual, 4);
    EXPECT_FLOAT_EQ(s.span, 4);
    // Second sweep, by hand: V(0) = 2 + 0.5*4 = 4, V(1) = max(-1 + 1, 4 + 0) = 4, V(2) = 0 + 0.5*4 = 2.
    std::vector<Value> third(3, 0);
    const SweepStats t = sweep(w.world, {0.5f, Backup::Optimal, nullptr}, next.data(), third.data());
    EXPECT_EQ(third, (std::vector<Value>{4, 4, 2}));
    EXPECT_FLOAT_EQ(t.residual, 2);
    EXPECT_FLOAT_EQ(t.span, 2);
}

TEST(ValueIteration, FlatSurfaceAtGamma095FindsTheTenStepGait) {
    auto w = makeFlat();
    const Solved s = solve(w.world, 0.95f);
    EXPECT_EQ(s.stop, StopReason::Converged);
    const PolicyCycle c = greedyCycle(w.world, s.values, 0.95f);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 10);
    EXPECT_FLOAT_EQ(c.averageReward, 0.4f);
}

TEST(ValueIteration, FlatSurfaceAtGamma09SettlesOnTheShorterEightStepGait) {
    auto w = makeFlat();
    const Solved s = solve(w.world, 0.9f);
    const PolicyCycle c = greedyCycle(w.world, s.values, 0.9f);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 8);
    EXPECT_FLOAT_EQ(c.averageReward, 0.375f);
}

TEST(ValueIteration, InPlaceAndSynchronousSweepsReachTheSameValues) {
    auto w = makeFlat();
    const Solved sync = solve(w.world, 0.95f, SweepMode::Synchronous);
    const Solved inPlace = solve(w.world, 0.95f, SweepMode::InPlace);
    EXPECT_LT(inPlace.sweeps, sync.sweeps) << "Gauss-Seidel uses fresher values";
    for (size_t s = 0; s < w.cells.size(); ++s) EXPECT_NEAR(sync.values[s], inPlace.values[s], 5e-3);
}

TEST(ValueIteration, GammaOneWithAPositiveCycleStopsAsDiverging) {
    auto w = makeFlat();
    const Solved s = solve(w.world, 1.0f);
    EXPECT_EQ(s.stop, StopReason::Diverging);
    EXPECT_LT(s.sweeps, 200) << "must notice within about the number of states";
}

TEST(ValueIteration, GammaOneShortestPathConvergesAfterThePathLength) {
    // A corridor of 6 cells to a terminal, -1 per step: V(start) = -5 exactly.
    auto w = makeWorld({"S....T"}, EdgeRule::Block, -1);
    const Solved s = solve(w.world, 1.0f);
    EXPECT_EQ(s.stop, StopReason::Converged);
    EXPECT_FLOAT_EQ(s.values[0], -5);
}

TEST(ValueIteration, StopsAtTheSweepLimit) {
    auto w = makeFlat();
    const Solved s = solve(w.world, 0.99f, SweepMode::Synchronous, 7);
    EXPECT_EQ(s.stop, StopReason::MaxSweeps);
    EXPECT_EQ(s.sweeps, 7);
}

TEST(ValueIteration, GreedyActionsKeepEveryTie) {
    // From the middle of a 3x3 bounce world with a uniform reward every move ties.
    auto w = makeWorld({"...", ".S.", "..."}, EdgeRule::Bounce, 1);
    std::vector<Value> v(9, 10);
    EXPECT_EQ(greedyActions(w.world, v.data(), 0.9f, w.at(1, 1)), 0xF);
    w.reward(1, 1, Left) = 2;
    EXPECT_EQ(greedyActions(w.world, v.data(), 0.9f, w.at(1, 1)), actionBit(Left));
}

TEST(ValueIteration, PolicyEvaluationOfAGivenPolicyMatchesTheClosedForm) {
    // A 1x2 bounce ring: the policy "right" in cell 0 (reward 1) and "left" in cell 1 (reward 0)
    // alternates, so V(0) = 1 / (1 - g^2) and V(1) = g / (1 - g^2).
    auto w = makeWorld({"S."}, EdgeRule::Bounce);
    w.reward(0, 0, Right) = 1;
    const ActionMask policy[2] = {actionBit(Right), actionBit(Left)};
    std::vector<Value> a(2, 0), b(2, 0);
    PlannerOptions o;
    o.gamma = 0.5f;
    o.backup = Backup::GivenPolicy;
    o.policy = policy;
    o.theta = 1e-7f;
    std::vector<uint8_t> marks(a.size());
    ValueIterationPlanner p(w.world, o, a.data(), b.data(), marks.data());
    EXPECT_EQ(p.run(), StopReason::Converged);
    EXPECT_NEAR(p.values()[0], 1 / (1 - 0.25), 1e-5);
    EXPECT_NEAR(p.values()[1], 0.5 / (1 - 0.25), 1e-5);
}
