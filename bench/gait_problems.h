// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The worlds of the sample-efficiency measurement (bench/sample_efficiency.h), each with its gamma and the
// average reward of its optimal gait: the paper's flat and rough surfaces, the kinematic crawler's surfaces as
// tables (at the virtual robot's 5x5 grid and at the crawler plugin's 9x13), the CS188 crawler, and copies of
// them with every reward multiplied by a factor (the scale-free rule must not notice).
#include <memory>
#include <string>
#include <vector>

#include "bench/owned_world.h"
#include "core/crawler_kinematics.h"
#include "core/deterministic_model.h"
#include "core/policy_cycle.h"
#include "core/robot_gait.h"

namespace crawlerlab::bench {

/** The true model of a world: delta and r, as buildDeterministicModel() gives them. */
struct TrueModel {
    std::vector<core::StateId> next;
    std::vector<core::Value> reward;
    core::DeterministicModel model;
    explicit TrueModel(const core::GridWorld& w) : next(core::stateCount(w) * core::kActionCount), reward(next.size()) {
        core::buildDeterministicModel(w, next.data(), reward.data());
        model = {core::stateCount(w), next.data(), reward.data()};
    }
};

/**
 * The average reward of the cycle that core's planner's greedy policy (solved to theta 1e-6) reaches from the
 * start: the best gait for that gamma, found by a method independent of the learners.
 */
inline core::Value plannedGaitAverage(const core::GridWorld& world, core::Value gamma) {
    const core::StateId n = core::stateCount(world);
    std::vector<core::Value> first(n, 0), second(n, 0), reward(n * core::kActionCount);
    std::vector<core::StateId> next(n * core::kActionCount);
    std::vector<core::ActionMask> policy(n);
    return core::bestGait(world, gamma, {first.data(), second.data(), next.data(), reward.data(), policy.data()})
        .averageReward;
}

/** A world with its gamma and optimal gait; it owns its storage, so it is not copied. */
struct GaitProblem {
    std::string name;
    core::Value gamma = 0.95f;
    core::Value optimalAverage = 0;
    OwnedWorld owned;                  // flat and rough
    std::vector<core::Value> rewards;  // the tabulated crawlers
    core::GridWorld world{};
};

/** gamma of the paper's surfaces (the gaits of docs/exercises.md) and of the crawlers (CS188's, the robot's 0.9). */
constexpr core::Value kGaitGamma = 0.95f;
constexpr core::Value kCrawlerGamma = 0.9f;

/** The paper's flat (lowRowScale 1) or rough (2) surface, every reward times `rewardScale`. */
inline std::unique_ptr<GaitProblem> paperSurface(const std::string& name, core::Value lowRowScale,
                                                 core::Value rewardScale = 1) {
    auto p = std::make_unique<GaitProblem>();
    p->name = name;
    p->gamma = kGaitGamma;
    p->owned = makeFlat(lowRowScale);
    for (core::Value& r : p->owned.rewards) r *= rewardScale;
    p->world = p->owned.refresh();
    p->optimalAverage = plannedGaitAverage(p->world, p->gamma);
    return p;
}

/** A kinematic crawler as the table of its expected rewards (tabulateCrawlerRewards), times `rewardScale`. */
inline std::unique_ptr<GaitProblem> tabulatedCrawler(const std::string& name, const core::CrawlerConfig& config,
                                                     core::Value rewardScale = 1) {
    auto p = std::make_unique<GaitProblem>();
    p->name = name;
    p->gamma = kCrawlerGamma;
    p->rewards.resize(core::stateCount(config) * core::kActionCount);
    core::tabulateCrawlerRewards(config, p->rewards.data());
    for (core::Value& r : p->rewards) r *= rewardScale;
    p->world = core::crawlerGridWorld(config, p->rewards.data());
    p->optimalAverage = plannedGaitAverage(p->world, p->gamma);
    return p;
}

/** The crawler plugin's surfaces (docs/crawler.md): the CS188 geometry at 9x13, moves in 8 straight pieces. */
inline core::CrawlerConfig pluginCrawler(const core::Surface& surface) {
    core::CrawlerConfig c = core::cs188Crawler();
    c.surface = surface;
    c.subSteps = 8;
    return c;
}

/** The worlds of the table in docs/performance.md, built once. */
struct GaitProblems {
    std::unique_ptr<GaitProblem> flat = paperSurface("flat", 1);
    std::unique_ptr<GaitProblem> rough = paperSurface("rough", 2);
    std::unique_ptr<GaitProblem> robotCarpet =
        tabulatedCrawler("carpet 5x5", core::robotCrawler(5, 5, core::carpetSurface()));
    std::unique_ptr<GaitProblem> robotTable =
        tabulatedCrawler("table 5x5", core::robotCrawler(5, 5, core::tableSurface()));
    std::unique_ptr<GaitProblem> robotSnow =
        tabulatedCrawler("snow 5x5", core::robotCrawler(5, 5, core::snowSurface()));
    std::unique_ptr<GaitProblem> carpet = tabulatedCrawler("carpet 9x13", pluginCrawler(core::carpetSurface()));
    std::unique_ptr<GaitProblem> table = tabulatedCrawler("table 9x13", pluginCrawler(core::tableSurface()));
    std::unique_ptr<GaitProblem> snow = tabulatedCrawler("snow 9x13", pluginCrawler(core::snowSurface()));
    std::unique_ptr<GaitProblem> cs188 = tabulatedCrawler("CS188", core::cs188Crawler());

    /** The goal's worlds that the robot's 5x5 grid shares: the paper's surfaces and the robot's. */
    std::vector<const GaitProblem*> fiveByFive() const {
        return {flat.get(), rough.get(), robotCarpet.get(), robotTable.get(), robotSnow.get()};
    }
    /** The 9x13 crawlers: the plugin's surfaces and CS188. */
    std::vector<const GaitProblem*> nineByThirteen() const {
        return {carpet.get(), table.get(), snow.get(), cs188.get()};
    }
};

inline const GaitProblems& gaitProblems() {
    static const GaitProblems problems;
    return problems;
}

}  // namespace crawlerlab::bench
