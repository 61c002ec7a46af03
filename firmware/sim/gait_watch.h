// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The virtual crawler's report of when the robot has its gait: after every move it reads the robot's own
// tables from the simulated RAM (firmware/app/robot.h, RobotProbe), computes the greedy cycle from them as the
// host computes it from downloaded tables (core/robot_gait.h), follows it through the surface the crawler walks
// on, and compares it with the surface's best gait at the robot's gamma. "Reached" is the first step from which
// it is the best and stays so to the end of the run.
#include <cstdint>
#include <map>
#include <vector>

#include "core/compact_learning.h"
#include "core/crawler_kinematics.h"
#include "core/policy_cycle.h"
#include "firmware/sim/virtual_crawler.h"

namespace crawlerlab {
namespace firmware {

class GaitWatch {
public:
    /** Watches `crawler` (started, with the options it was started with); false in `ok()` without the probe. */
    GaitWatch(VirtualCrawler& crawler, const VirtualCrawlerOptions& options);

    /** The firmware has the probe and the grid is one a firmware can have (2x2 to 10x10; it must be the ELF's). */
    bool ok() const {
        return probe_ >= 0 && grid_.rows >= 2 && grid_.cols >= 2 && grid_.rows <= 10 && grid_.cols <= 10;
    }

    /** The robot's learned steps so far. */
    uint32_t steps() const { return steps_; }
    /** The first step from which the greedy cycle has been the best one; -1 when it is not the best now. */
    int64_t reachedStep() const { return reachedStep_; }
    /** The simulated time at which that step had been learned. */
    double reachedSeconds() const { return reachedSeconds_; }
    /**
     * The same for a cycle that pays at least kNearShare of the best gait's average on the true surface: the
     * whole-count encoder cannot always tell the best gait from one a few percent slower (docs/performance.md).
     */
    int64_t nearStep() const { return nearStep_; }
    double nearSeconds() const { return nearSeconds_; }
    static constexpr double kNearShare = 0.9;
    /** The robot's greedy cycle after the last step, followed through the true surface. */
    const core::PolicyCycle& cycle() const { return cycle_; }
    /** The surface's best gait at the robot's current gamma. */
    const core::PolicyCycle& best() const { return best_; }
    /** The robot's gamma (Q1.15) and algorithm (protocol::Algorithm) at the last step. */
    uint16_t gamma() const { return gamma_; }
    uint8_t algorithm() const { return algorithm_; }
    /** The start cell the cycles are followed from, as the firmware's. */
    uint16_t start() const { return start_; }

private:
    void onMove();
    const core::PolicyCycle& bestFor(uint16_t gammaQ15);

    VirtualCrawler& crawler_;
    core::CompactGrid grid_;
    uint16_t start_;
    int32_t probe_;
    std::vector<core::Value> truthRewards_;
    core::GridWorld world_;
    std::vector<core::StateId> next_;
    core::DeterministicModel truth_;
    std::map<uint16_t, core::PolicyCycle> bestByGamma_;
    uint32_t steps_ = 0;
    int64_t reachedStep_ = -1;
    double reachedSeconds_ = 0;
    int64_t nearStep_ = -1;
    double nearSeconds_ = 0;
    core::PolicyCycle cycle_{};
    core::PolicyCycle best_{};
    uint16_t gamma_ = 0;
    uint8_t algorithm_ = 0;
};

}  // namespace firmware
}  // namespace crawlerlab
