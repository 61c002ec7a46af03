// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Sample efficiency of the exploration rules: learning steps until the greedy policy's cycle from the start
// first reaches the optimal average reward, over seeds 1-100, for every rule with the online value-iteration
// agent and with Q-learning, on every world of bench/gait_problems.h; then the best rule on copies of the worlds
// with every reward multiplied by a factor. Every benchmark runs once (the figures are step counts, not times);
// the Markdown tables for docs/performance.md are printed at exit: each cell is median / 90th percentile / share
// within 1000 steps.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bench/exploration_setups.h"

namespace {

namespace core = crawlerlab::core;
namespace lab = crawlerlab::bench;

std::string steps(double s) {
    if (s < 0) return "> 1000";
    char text[32];
    std::snprintf(text, sizeof text, s == static_cast<int>(s) ? "%.0f" : "%.1f", s);
    return text;
}

std::string cell(const lab::SampleEfficiency& e) {
    char share[16];
    std::snprintf(share, sizeof share, "%.0f %%", 100 * e.withinWindow);
    return steps(e.median) + " / " + steps(e.percentile90) + " / " + share;
}

struct Row {
    std::string agent, rule;
    std::vector<lab::SampleEfficiency> cells;
    std::string note;  ///< the scaled rows: how many seeds took exactly as many steps as at x 1
};

struct WorldName {
    std::string name;
    double optimalAverage;
};

std::vector<WorldName> namesOf(const std::vector<const lab::GaitProblem*>& worlds) {
    std::vector<WorldName> names;
    for (const lab::GaitProblem* w : worlds) names.push_back({w->name, w->optimalAverage});
    return names;
}

// Printed when the program ends, after Google Benchmark's own table. The worlds' names are copies: the worlds
// (a function's static, made after this object) are gone by then.
struct Tables {
    std::vector<Row> small, large, scaled;
    std::vector<std::string> scaledColumns;
    std::vector<WorldName> smallWorlds, largeWorlds;
    ~Tables() {
        print("5x5: the paper's surfaces and the robot's", smallWorlds, small);
        print("9x13: the crawler plugin's surfaces and CS188", largeWorlds, large);
        if (scaled.empty()) return;
        std::printf(
            "\nEvery reward times a factor (the columns), best rule and epsilon-greedy 0.1:\n\n| world | rule |");
        for (const std::string& c : scaledColumns) std::printf(" %s |", c.c_str());
        std::printf(" seeds as at x 1 |\n|---|---|");
        for (size_t i = 0; i <= scaledColumns.size(); ++i) std::printf("---:|");
        std::printf("\n");
        for (const Row& r : scaled) {
            std::printf("| %s | %s |", r.agent.c_str(), r.rule.c_str());
            for (const lab::SampleEfficiency& e : r.cells) std::printf(" %s |", cell(e).c_str());
            std::printf(" %s |\n", r.note.c_str());
        }
    }
    static void print(const char* title, const std::vector<WorldName>& worlds, const std::vector<Row>& rows) {
        if (rows.empty()) return;
        std::printf("\n%s (optimal average per step:", title);
        for (const WorldName& w : worlds) std::printf(" %s %.4f,", w.name.c_str(), w.optimalAverage);
        std::printf(")\n\n| agent | rule |");
        for (const WorldName& w : worlds) std::printf(" %s |", w.name.c_str());
        std::printf("\n|---|---|");
        for (size_t i = 0; i < worlds.size(); ++i) std::printf("---:|");
        std::printf("\n");
        for (const Row& r : rows) {
            std::printf("| %s | %s |", r.agent.c_str(), r.rule.c_str());
            for (const lab::SampleEfficiency& e : r.cells) std::printf(" %s |", cell(e).c_str());
            std::printf("\n");
        }
    }
};
Tables tables;

using StepsToGait = std::function<int(const lab::GaitProblem&, uint32_t)>;

void measure(benchmark::State& state, const char* agent, const char* rule, const StepsToGait& run) {
    Row small{agent, rule, {}, {}}, large{agent, rule, {}, {}};
    for (auto _ : state) {
        small.cells.clear();
        large.cells.clear();
        for (const lab::GaitProblem* w : lab::gaitProblems().fiveByFive())
            small.cells.push_back(lab::measureSeeds([&](uint32_t seed) { return run(*w, seed); }));
        for (const lab::GaitProblem* w : lab::gaitProblems().nineByThirteen())
            large.cells.push_back(lab::measureSeeds([&](uint32_t seed) { return run(*w, seed); }));
    }
    state.counters["flat_median"] = small.cells[0].median;
    state.counters["rough_median"] = small.cells[1].median;
    state.counters["cs188_median"] = large.cells.back().median;
    // Against the baseline measured in this run, the first row of the agent: epsilon-greedy 0.1, the paper's rule
    // (a median of "> 1000" counts as 1000, so a ratio against it is at most what it says).
    const Row* baseline = nullptr;
    for (const Row& r : tables.small)
        if (r.agent == agent) {
            baseline = &r;
            break;
        }
    auto ratio = [](const lab::SampleEfficiency& e, const lab::SampleEfficiency& b) {
        const double m = e.median < 0 ? 1000 : e.median, mb = b.median < 0 ? 1000 : b.median;
        return m / mb;
    };
    if (baseline) {
        state.counters["flat_vs_paper"] = ratio(small.cells[0], baseline->cells[0]);
        state.counters["carpet_vs_paper"] = ratio(small.cells[2], baseline->cells[2]);
    }
    if (tables.smallWorlds.empty()) {
        tables.smallWorlds = namesOf(lab::gaitProblems().fiveByFive());
        tables.largeWorlds = namesOf(lab::gaitProblems().nineByThirteen());
    }
    tables.small.push_back(small);
    tables.large.push_back(large);
}

// The scale test: the world rebuilt with every reward times each factor; the rule must give the same figures.
const float kFactors[] = {1, 10, 0.1f, 8, 0.125f};

std::vector<std::unique_ptr<lab::GaitProblem>> scaledCopies(const std::string& world, float factor) {
    std::vector<std::unique_ptr<lab::GaitProblem>> out;
    if (world == "flat") out.push_back(lab::paperSurface("flat", 1, factor));
    if (world == "rough") out.push_back(lab::paperSurface("rough", 2, factor));
    if (world == "carpet 5x5")
        out.push_back(lab::tabulatedCrawler(world, core::robotCrawler(5, 5, core::carpetSurface()), factor));
    if (world == "CS188") out.push_back(lab::tabulatedCrawler(world, core::cs188Crawler(), factor));
    return out;
}

void BM_Scaled(benchmark::State& state, std::string world, lab::OnlineRuleSetup rule) {
    Row row{world, rule.name, {}, {}};
    for (auto _ : state) {
        row.cells.clear();
        row.note.clear();
        std::vector<int> atOne;
        for (float factor : kFactors) {
            const auto copies = scaledCopies(world, factor);
            std::vector<int> perSeed;
            row.cells.push_back(lab::measureSeeds([&](uint32_t seed) {
                perSeed.push_back(lab::onlineStepsToGait(*copies[0], rule.options, seed));
                return perSeed.back();
            }));
            if (factor == 1) {
                atOne = perSeed;
                continue;
            }
            int same = 0;
            for (size_t i = 0; i < perSeed.size(); ++i) same += perSeed[i] == atOne[i];
            row.note += (row.note.empty() ? "" : ", ") + std::to_string(same);
        }
    }
    tables.scaled.push_back(row);
}

const bool registered = [] {
    for (const lab::OnlineRuleSetup& r : lab::onlineRuleSetups())
        benchmark::RegisterBenchmark(("BM_SampleEfficiency/online/" + std::string(r.name)).c_str(),
                                     [r](benchmark::State& state) {
                                         measure(state, "online VI", r.name,
                                                 [&](const lab::GaitProblem& w, uint32_t seed) {
                                                     return lab::onlineStepsToGait(w, r.options, seed);
                                                 });
                                     })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    for (const lab::QRuleSetup& r : lab::qLearningRuleSetups())
        benchmark::RegisterBenchmark(("BM_SampleEfficiency/qlearning/" + std::string(r.name)).c_str(),
                                     [r](benchmark::State& state) {
                                         measure(state, "Q-learning", r.name,
                                                 [&](const lab::GaitProblem& w, uint32_t seed) {
                                                     return lab::qLearningStepsToGait(w, r.options, seed);
                                                 });
                                     })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    for (const float f : kFactors) {
        char name[16];
        std::snprintf(name, sizeof name, "x %g", f);
        tables.scaledColumns.push_back(name);
    }
    const lab::OnlineRuleSetup scaledRules[] = {{"scale-free counter (best)", lab::bestOnlineRule()},
                                                {"epsilon-greedy, eps 0.1", lab::paperEpsilonGreedy()}};
    for (const char* world : {"flat", "rough", "carpet 5x5", "CS188"})
        for (const lab::OnlineRuleSetup& r : scaledRules)
            benchmark::RegisterBenchmark(("BM_ScaledRewards/" + std::string(world) + "/" + r.name).c_str(), BM_Scaled,
                                         std::string(world), r)
                ->Iterations(1)
                ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace
