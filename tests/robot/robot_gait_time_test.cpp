// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Time to the gait on both robots (docs/performance.md, "The laboratory
// crawler"): the real images in simavr learn on board (Algorithm 1, gamma 0.9,
// the paper's epsilon-greedy 0.1, chosen at power-up) on the 5x5 carpet, and the host watches
// over the link. Two figures:
//   - the time to its gait: the first simulated second from which the body's
//     speed over every following 10 s stays at 90 % of the speed of the gait
//     the robot ends in (what a class sees: the robot crawls at its pace);
//   - whether, and when first, the greedy cycle of the robot's belief (its R and
//     V, downloaded every 2 s) pays the optimal average of the exact kinematic
//     crawler (bench/sample_efficiency.h, as the host's figures do).
// Deterministic: the firmware's seed is fixed and simavr runs on simulated time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "bench/sample_efficiency.h"
#include "core/value_iteration.h"
#include "robotlink/robot_link.h"
#include "tests/robot/sim_transport.h"

namespace crawlerlab::robot {
namespace {

using crawlerlab::robot::testing::SimTransport;
using firmware::VirtualRobot;

const core::Value kRobotGamma = 29491.0f / 32768.0f;  // the firmware's default (firmware/app/config.h)
const core::StateId kStart = 2 * 5 + 2;               // the firmware's start cell, the middle of 5x5

/** The exact 5x5 carpet crawler: its true model and its optimal gait at the robot's gamma. */
struct CarpetGait {
    std::vector<core::Value> rewards;
    core::GridWorld world;
    core::Value optimalAverage = 0;
    CarpetGait() {
        core::CrawlerConfig config = core::cs188Crawler();
        config.geometry.rows = config.geometry.cols = 5;
        config.subSteps = 16;  // the virtual robots move their joints continuously
        config.start = kStart;
        rewards.resize(core::stateCount(config) * core::kActionCount);
        core::tabulateCrawlerRewards(config, rewards.data());
        world = core::crawlerGridWorld(config, rewards.data());
        std::vector<core::Value> a(25, 0), b(25, 0);
        core::PlannerOptions options;
        options.gamma = kRobotGamma;
        options.theta = 1e-6f;
        core::ValueIterationPlanner planner(world, options, a.data(), b.data(), nullptr);  // gamma < 1
        planner.run();
        const bench::TrueModel truth(world);
        std::vector<core::ActionMask> policy(25);
        optimalAverage =
            core::greedyCycleIn(truth.model, planner.values(), kRobotGamma, truth.model, kStart, policy.data())
                .averageReward;
    }
};

struct GaitRun {
    double secondsToGait = -1;  ///< simulated seconds of walking until its pace holds
    uint32_t stepsToGait = 0;
    double pace = 0;  ///< the learned gait's body speed, units per second
    double stepsPerSecond = 0;
    double firstOptimal = -1;  ///< seconds until the belief's greedy cycle first paid the optimal average
};

GaitRun run(VirtualRobot kind, const CarpetGait& gait, double seconds = 90) {
    firmware::VirtualCrawler crawler;
    firmware::VirtualCrawlerOptions o;
    o.robot = kind;
    o.elf = kind == VirtualRobot::Lab ? CRAWLERLAB_FIRMWARE_LAB_ELF : CRAWLERLAB_FIRMWARE_ELF;
    o.resetLearning = true;
    o.robotExploration = static_cast<int>(proto::Exploration::EpsilonGreedy);
    std::string error;
    EXPECT_TRUE(crawler.start(o, error)) << error;
    crawler.run(0.2);
    SimTransport transport(crawler);
    RobotLink link(transport);
    link.hello();
    link.simple(proto::MessageType::StartWalking);
    const double start = crawler.seconds();
    const bench::TrueModel truth(gait.world);
    GaitRun result;
    std::vector<double> bodyX;  // the body's position at every simulated second of walking
    std::vector<uint32_t> stepsAt;
    for (double next = start; crawler.seconds() - start < seconds; next += 2) {
        while (crawler.seconds() < next) {
            bodyX.push_back(crawler.bodyX());
            stepsAt.push_back(link.status().steps);
            crawler.run(1);
        }
        if (result.firstOptimal >= 0) continue;
        const std::vector<uint8_t> r = link.readTable(proto::TableId::Rewards);
        const std::vector<uint8_t> v = link.readTable(proto::TableId::Values);
        std::vector<core::Value> rewards(r.size() / 2), values(v.size() / 4);
        for (size_t i = 0; i < rewards.size(); ++i) rewards[i] = proto::readI16(&r[i * 2]);
        for (size_t i = 0; i < values.size(); ++i) values[i] = proto::readI32(&v[i * 4]) / 65536.0f;
        const core::DeterministicModel belief = {25, truth.next.data(), rewards.data()};
        std::vector<core::ActionMask> policy(25);
        if (bench::reachesGait(
                core::greedyCycleIn(belief, values.data(), kRobotGamma, truth.model, kStart, policy.data()),
                gait.optimalAverage))
            result.firstOptimal = crawler.seconds() - start;
    }
    // Speeds over 10 s windows; the gait's pace is the mean of the last 30 s.
    const size_t n = bodyX.size();
    const int window = 10;
    if (n < 40) return result;
    result.pace = (bodyX[n - 1] - bodyX[n - 31]) / 30;
    result.stepsPerSecond = double(stepsAt[n - 1] - stepsAt[n - 31]) / 30;
    size_t from = n - window;  // the earliest second from which every window keeps 90 % of the pace
    for (size_t t = n - window; t-- > 0;) {
        if ((bodyX[t + window] - bodyX[t]) / window < 0.9 * result.pace) break;
        from = t;
    }
    result.secondsToGait = static_cast<double>(from);
    result.stepsToGait = stepsAt[from];
    return result;
}

TEST(GaitTime, BothRobotsLearnTheCarpetGaitAndTheLabRobotCrawlsFaster) {
    const CarpetGait gait;
    ASSERT_GT(gait.optimalAverage, 0);
    const GaitRun prototype = run(VirtualRobot::Prototype, gait);
    const GaitRun lab = run(VirtualRobot::Lab, gait);
    for (const auto& [name, r] : {std::pair{"prototype", prototype}, std::pair{"lab", lab}})
        std::printf(
            "%s: its gait after %.0f s and %u steps; pace %.1f units/s at %.2f steps/s; the exact "
            "kinematics' optimal cycle (%.2f per move) first greedy after %.0f s\n",
            name, r.secondsToGait, r.stepsToGait, r.pace, r.stepsPerSecond, gait.optimalAverage, r.firstOptimal);
    // Both crawl forward at a steady pace within 85 s of walking (measured: 43 s for the prototype, 77 s for the lab
    // robot, since both images keep the running mean of r(s,a) under epsilon-greedy too; 52 s and 61 s with the
    // last count); the lab robot's moves end when its servos arrive (about 100 ms) instead of after 150 ms, so it
    // makes more steps per second and covers more ground.
    EXPECT_GE(prototype.secondsToGait, 0);
    EXPECT_LE(prototype.secondsToGait, 85);
    EXPECT_GE(lab.secondsToGait, 0);
    EXPECT_LE(lab.secondsToGait, 85);
    EXPECT_GT(lab.stepsPerSecond, 1.4 * prototype.stepsPerSecond);
    EXPECT_GT(prototype.pace, 20);
    EXPECT_GT(lab.pace, prototype.pace);
}

}  // namespace
}  // namespace crawlerlab::robot
