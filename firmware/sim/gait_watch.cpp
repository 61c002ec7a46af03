// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/gait_watch.h"

#include "core/deterministic_model.h"
#include "core/protocol/messages.h"
#include "core/robot_gait.h"

namespace crawlerlab {
namespace firmware {

namespace {

// RobotProbe on the ATmega32: three 16-bit addresses. LearnerParameters: gamma, epsilon, alpha (u16), then
// algorithm and exploration (u8). The tables: R (int16, states * 4) then V (int32, states), or Q (int16).
const uint32_t kProbeTables = 0, kProbeParameters = 2, kProbeSteps = 4;
const uint32_t kParameterGamma = 0, kParameterAlgorithm = 6;

}  // namespace

GaitWatch::GaitWatch(VirtualCrawler& crawler, const VirtualCrawlerOptions& options)
    : crawler_(crawler),
      grid_{static_cast<uint8_t>(options.rows), static_cast<uint8_t>(options.cols)},
      start_(static_cast<uint16_t>((options.rows / 2) * options.cols + options.cols / 2)),
      probe_(crawler.symbol("crawler_probe")) {
    const core::CrawlerConfig config =
        core::robotCrawler(options.rows, options.cols, core::defaultSurface(options.surface));
    truthRewards_.resize(core::stateCount(config) * core::kActionCount);
    core::tabulateCrawlerRewards(config, truthRewards_.data());
    // Counts per unit of travel: the encoder's scale (the slip has mean 1).
    for (core::Value& r : truthRewards_) r *= static_cast<core::Value>(options.countsPerUnit);
    world_ = core::crawlerGridWorld(config, truthRewards_.data());
    next_.resize(truthRewards_.size());
    std::vector<core::Value> reward(truthRewards_.size());
    core::buildDeterministicModel(world_, next_.data(), reward.data());
    truth_ = {core::stateCount(world_), next_.data(), truthRewards_.data()};
    if (ok()) crawler_.onMoveStart([this] { onMove(); });
}

const core::PolicyCycle& GaitWatch::bestFor(uint16_t gammaQ15) {
    auto it = bestByGamma_.find(gammaQ15);
    if (it != bestByGamma_.end()) return it->second;
    const core::StateId n = core::stateCount(world_);
    std::vector<core::Value> first(n), second(n), reward(n * core::kActionCount);
    std::vector<core::StateId> next(n * core::kActionCount);
    std::vector<core::ActionMask> policy(n);
    const core::PolicyCycle best =
        core::bestGait(world_, core::protocol::fromQ15(gammaQ15),
                       {first.data(), second.data(), next.data(), reward.data(), policy.data()});
    return bestByGamma_[gammaQ15] = best;
}

void GaitWatch::onMove() {
    const uint32_t probe = static_cast<uint32_t>(probe_);
    const uint32_t tables = crawler_.ram16(probe + kProbeTables);
    const uint32_t parameters = crawler_.ram16(probe + kProbeParameters);
    const uint32_t steps = crawler_.ram32(crawler_.ram16(probe + kProbeSteps));
    if (steps == steps_) return;  // a move the robot will not learn from (the first, a remote step)
    steps_ = steps;
    gamma_ = crawler_.ram16(parameters + kParameterGamma);
    algorithm_ = crawler_.ram(parameters + kParameterAlgorithm);
    const int states = grid_.states();
    std::vector<core::ActionMask> policy(states);
    if (algorithm_ == 1) {  // Q-learning: Q in Q.6 (core/compact_learning.h)
        std::vector<core::Value> q(states * core::kActionCount);
        for (int i = 0; i < states * core::kActionCount; ++i)
            q[i] = static_cast<int16_t>(crawler_.ram16(tables + 2 * i)) / 64.0f;
        core::robotGreedyPolicyFromQ(grid_, q.data(), policy.data());
    } else {
        std::vector<int16_t> rewards(states * core::kActionCount);
        std::vector<core::Value> values(states);
        for (int i = 0; i < states * core::kActionCount; ++i)
            rewards[i] = static_cast<int16_t>(crawler_.ram16(tables + 2 * i));
        const uint32_t valuesAt = tables + 2 * states * core::kActionCount;
        for (int s = 0; s < states; ++s)
            values[s] = core::protocol::fromQ16_16(static_cast<int32_t>(crawler_.ram32(valuesAt + 4 * s)));
        core::robotGreedyPolicy(grid_, rewards.data(), values.data(), core::protocol::fromQ15(gamma_), policy.data());
    }
    cycle_ = core::findPolicyCycle(truth_, policy.data(), start_);
    best_ = bestFor(gamma_);
    const bool near = cycle_.found && best_.found && cycle_.averageReward >= kNearShare * best_.averageReward;
    if (!near) {
        nearStep_ = -1;
    } else if (nearStep_ < 0) {
        nearStep_ = steps;
        nearSeconds_ = crawler_.seconds();
    }
    if (!core::isBestGait(cycle_, best_)) {
        reachedStep_ = -1;
    } else if (reachedStep_ < 0) {
        reachedStep_ = steps;
        reachedSeconds_ = crawler_.seconds();
    }
}

}  // namespace firmware
}  // namespace crawlerlab
