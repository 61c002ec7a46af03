// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The parameter search behind the scale-free counter rule's defaults (docs/performance.md, "Sample efficiency of
// exploration rules"): the online agent with core::ExplorationRule::RangeCounter over a grid of the bonus c
// (rangeBonus), the optimism rho (rangeOptimism), the tie rule and the agent's planning gamma, on the tuning seeds
// of all nine worlds (the five 5x5 and the four 9x13 ones), with per world the median, p90 and share within 1000
// steps. A set "keeps the 5x5 goal" when every 5x5 world has median <= 66 and every seed within 1000; among those
// the sets are ranked by their largest 9x13 median. The best set is then measured on the reported seeds 1-100.
//
//   crawlerlab_bench_exploration_search [--seeds FIRST-LAST] [--top N]
//
// Seeds 101-140 by default (about two minutes of CPU); --seeds 101-200 is the full tuning set. It keeps the 5x5
// defaults of docs/performance.md; no set of the grid reaches the 9x13 goal (the doc gives the figures and why).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/exploration_setups.h"

namespace lab = crawlerlab::bench;
using namespace crawlerlab::core;

namespace {

constexpr double kGoalMedian = 66;

struct Candidate {
    Value bonus;
    Value optimism;
    TieBreak tie;
    Value gamma;  ///< the agent's planning gamma; 0 = the world's own (0.95 for flat and rough, 0.9 the crawlers)
};

struct Scored {
    Candidate set;
    std::vector<lab::SampleEfficiency> perWorld;  ///< in the order of worlds()
    bool keeps5x5 = false;
    double worst9x13Median = 0;  ///< the largest 9x13 median; a median beyond the window counts as infinite
};

std::vector<const lab::GaitProblem*> worlds() {
    std::vector<const lab::GaitProblem*> all = lab::gaitProblems().fiveByFive();
    for (const lab::GaitProblem* w : lab::gaitProblems().nineByThirteen()) all.push_back(w);
    return all;
}

const char* tieName(TieBreak t) {
    return t == TieBreak::Random ? "random" : t == TieBreak::RepeatLast ? "repeat-last" : "first-in-order";
}

OnlineValueIterationOptions optionsFor(const Candidate& c) {
    OnlineValueIterationOptions o = lab::bestOnlineRule();
    o.exploration.rangeBonus = c.bonus;
    o.exploration.rangeOptimism = c.optimism;
    o.exploration.tieBreak = c.tie;
    return o;
}

/** The rule on one world: the target is the optimal gait at the world's gamma, whatever gamma the agent plans. */
lab::SampleEfficiency measure(const lab::GaitProblem& w, const Candidate& c, uint32_t first, uint32_t last) {
    OnlineValueIterationOptions o = optionsFor(c);
    o.gamma = c.gamma > 0 ? c.gamma : w.gamma;
    std::vector<int> steps;
    for (uint32_t seed = first; seed <= last; ++seed)
        steps.push_back(lab::onlineStepsToGaitIn(w.world, w.optimalAverage, o, seed));
    return lab::summarise(steps);
}

Scored score(const Candidate& c, uint32_t first, uint32_t last) {
    Scored s{c, {}, true, 0};
    const std::vector<const lab::GaitProblem*> all = worlds();
    for (size_t i = 0; i < all.size(); ++i) {
        const lab::SampleEfficiency e = measure(*all[i], c, first, last);
        s.perWorld.push_back(e);
        const double median = e.median < 0 ? 1e9 : e.median;
        if (i < 5 && (median > kGoalMedian || e.withinWindow < 1)) s.keeps5x5 = false;
        if (i >= 5 && median > s.worst9x13Median) s.worst9x13Median = median;
    }
    return s;
}

std::string cell(const lab::SampleEfficiency& e) {
    char median[16] = ">1000", p90[16] = ">1000", b[64];
    if (e.median >= 0) std::snprintf(median, sizeof median, "%g", e.median);
    if (e.percentile90 >= 0) std::snprintf(p90, sizeof p90, "%d", e.percentile90);
    std::snprintf(b, sizeof b, "%s/%s/%.0f%%", median, p90, 100 * e.withinWindow);
    return b;
}

void printRow(const Scored& s) {
    char gamma[16] = "world";
    if (s.set.gamma > 0) std::snprintf(gamma, sizeof gamma, "%g", static_cast<double>(s.set.gamma));
    std::printf("c %-5g rho %-5g %-12s gamma %-5s %s", static_cast<double>(s.set.bonus),
                static_cast<double>(s.set.optimism), tieName(s.set.tie), gamma, s.keeps5x5 ? "5x5 ok" : "5x5 NO");
    for (const lab::SampleEfficiency& e : s.perWorld) std::printf(" | %s", cell(e).c_str());
    std::printf("\n");
    std::fflush(stdout);
}

/**
 * Why the 9x13 grids take longer: per world its states, the (s, a) pairs that exist, the best gait's lead-in and
 * length, and for the rule the median number of distinct pairs it had tried when its greedy cycle first was the
 * best gait (over the seeds, runs that never got there left out).
 */
void printWhy(const Candidate& c, uint32_t first, uint32_t last) {
    std::printf("\nworld | states | pairs | best gait lead-in + length | median steps | median pairs tried then\n");
    for (const lab::GaitProblem* w : worlds()) {
        const lab::TrueModel truth(w->world);
        const StateId n = stateCount(w->world);
        int pairs = 0;
        for (StateId s = 0; s < n; ++s) pairs += actionCount(modelActions(truth.model, s));
        std::vector<Value> a(n), b(n), reward(n * kActionCount);
        std::vector<StateId> next(n * kActionCount);
        std::vector<ActionMask> policy(n);
        const PolicyCycle gait =
            bestGait(w->world, w->gamma, {a.data(), b.data(), next.data(), reward.data(), policy.data()});
        OnlineValueIterationOptions o = optionsFor(c);
        o.gamma = c.gamma > 0 ? c.gamma : w->gamma;
        std::vector<int> steps, tried;
        for (uint32_t seed = first; seed <= last; ++seed) {
            int pairsTried = 0;
            const int t = lab::onlineStepsToGaitIn(w->world, w->optimalAverage, o, seed, lab::kSampleEfficiencyWindow,
                                                   &pairsTried);
            if (t < 0) continue;
            steps.push_back(t);
            tried.push_back(pairsTried);
        }
        if (steps.empty()) {
            std::printf("%s | never within %d steps\n", w->name.c_str(), lab::kSampleEfficiencyWindow);
            continue;
        }
        const lab::SampleEfficiency e = lab::summarise(steps), p = lab::summarise(tried);
        std::printf("%s | %d | %d | %d + %d | %g | %g\n", w->name.c_str(), static_cast<int>(n), pairs,
                    static_cast<int>(gait.leadIn), static_cast<int>(gait.length), e.median, p.median);
    }
}

bool parseSeeds(const char* text, uint32_t& first, uint32_t& last) {
    char* end = nullptr;
    const unsigned long a = std::strtoul(text, &end, 10);
    if (end == text || *end != '-') return false;
    const char* second = end + 1;
    const unsigned long b = std::strtoul(second, &end, 10);
    if (end == second || *end != '\0' || a < 1 || b < a || b > 100000) return false;
    first = static_cast<uint32_t>(a);
    last = static_cast<uint32_t>(b);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    uint32_t first = lab::kTuningSeedsFrom, last = lab::kTuningSeedsFrom + 39;
    size_t top = 10;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
            if (!parseSeeds(argv[++i], first, last)) {
                std::fprintf(stderr, "--seeds: expected FIRST-LAST (1 <= FIRST <= LAST), got '%s'\n", argv[i]);
                return 2;
            }
        } else if (std::strcmp(argv[i], "--top") == 0 && i + 1 < argc) {
            char* end = nullptr;
            const long n = std::strtol(argv[++i], &end, 10);
            if (end == argv[i] || *end != '\0' || n < 1 || n > 10000) {
                std::fprintf(stderr, "--top: expected a count from 1 to 10000, got '%s'\n", argv[i]);
                return 2;
            }
            top = static_cast<size_t>(n);
        } else {
            std::fprintf(stderr, "usage: %s [--seeds FIRST-LAST] [--top N]\n", argv[0]);
            return 2;
        }
    }
    if (first <= lab::kSampleEfficiencySeeds)
        std::fprintf(stderr, "note: seeds %u-%u include the reported seeds 1-%u; tune on %u and above\n", first, last,
                     lab::kSampleEfficiencySeeds, lab::kTuningSeedsFrom);

    std::printf("seeds %u-%u; cells median/p90/within 1000; worlds:", first, last);
    for (const lab::GaitProblem* w : worlds()) std::printf(" | %s", w->name.c_str());
    std::printf("\n");

    // c and rho on both tie rules that draw random numbers (first-in-order ties make every seed one run), at the
    // agent's planning gamma of the world (0.95 flat and rough, 0.9 the crawlers) and at 0.85, 0.95 and 0.99 on
    // every world: a shorter horizon discounts far untried pairs, a longer one their long-run optimism.
    std::vector<Candidate> grid;
    for (Value gamma : {0.0f, 0.85f, 0.95f, 0.99f})
        for (TieBreak t : {TieBreak::RepeatLast, TieBreak::Random})
            for (Value c : {0.5f, 0.75f, 1.0f, 1.25f, 1.5f, 2.0f, 2.5f, 3.0f, 4.0f, 6.0f})
                for (Value rho : {0.0f, 0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f}) grid.push_back({c, rho, t, gamma});

    std::vector<Scored> scored;
    for (const Candidate& c : grid) {
        scored.push_back(score(c, first, last));
        printRow(scored.back());
    }
    auto byGoalThen9x13 = [](const Scored& a, const Scored& b) {
        if (a.keeps5x5 != b.keeps5x5) return a.keeps5x5;
        return a.worst9x13Median < b.worst9x13Median;
    };
    std::stable_sort(scored.begin(), scored.end(), byGoalThen9x13);
    // A finer grid around the best set: c and rho times 0.75 ... 1.25, both random tie rules.
    const Candidate centre = scored.front().set;
    std::printf("\nrefined around c %g, rho %g:\n", static_cast<double>(centre.bonus),
                static_cast<double>(centre.optimism));
    for (Value kc : {0.75f, 0.875f, 1.0f, 1.125f, 1.25f})
        for (Value kr : {0.75f, 0.875f, 1.0f, 1.125f, 1.25f})
            for (TieBreak t : {TieBreak::RepeatLast, TieBreak::Random}) {
                if (kc == 1 && kr == 1 && t == centre.tie) continue;
                scored.push_back(score({centre.bonus * kc, centre.optimism * kr, t, centre.gamma}, first, last));
                printRow(scored.back());
            }
    std::stable_sort(scored.begin(), scored.end(), byGoalThen9x13);
    std::printf("\nbest %zu (5x5 goal kept first, then by the largest 9x13 median):\n", top);
    for (size_t i = 0; i < top && i < scored.size(); ++i) printRow(scored[i]);

    // The other end of the trade-off: every seed of every world within 1000, 5x5 goal or not, by the 9x13 median.
    std::vector<Scored> allWithin;
    for (const Scored& s : scored)
        if (std::all_of(s.perWorld.begin(), s.perWorld.end(),
                        [](const lab::SampleEfficiency& e) { return e.withinWindow == 1.0; }))
            allWithin.push_back(s);
    std::stable_sort(allWithin.begin(), allWithin.end(),
                     [](const Scored& a, const Scored& b) { return a.worst9x13Median < b.worst9x13Median; });
    std::printf("\nbest %zu with every seed of every world within 1000, by the largest 9x13 median:\n", top);
    for (size_t i = 0; i < top && i < allWithin.size(); ++i) printRow(allWithin[i]);

    std::printf("\non the reported seeds 1-%u, the best set, then the fastest at 9x13 with every seed within:\n",
                lab::kSampleEfficiencySeeds);
    const Scored& best = scored.front();
    printRow(score(best.set, 1, lab::kSampleEfficiencySeeds));
    if (!allWithin.empty()) printRow(score(allWithin.front().set, 1, lab::kSampleEfficiencySeeds));
    printWhy(best.set, 1, lab::kSampleEfficiencySeeds);
    return 0;
}
