// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The real ELF in simavr as `crawlerlab-vcrawler --report` measures it (docs/performance.md, "Time to the gait"):
// when the robot's own greedy cycle, computed from its R and V in the simulated RAM, pays nearly the best gait's
// average on the true surface, for the counter rule against the paper's epsilon-greedy; and the stack's
// high-water mark of both images. Step counts and bytes, not wall times.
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
int64_t nearStep(proto::Exploration rule, uint32_t seed, double seconds) {
    VirtualCrawler crawler;
    std::string error;
    const VirtualCrawlerOptions o = walking(rule, seed);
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

TEST(VirtualCrawlerGait, TheStackKeepsItsReserveWhileWalkingAndAnsweringTheHost) {
    // 20 s of walking with telemetry, then a full table read: the deepest paths (the sweep under the tick and
    // UART interrupts, a ReadTable reply). The painted bytes never reached are what the stack has left.
    struct Image {
        const char* elf;
        int rows, cols;
        int atLeast;
    };
    // 64 B for 5x5; the 10x10 image is short of that goal (docs/performance.md, "Firmware"): this guards what
    // it has.
    const Image images[] = {{CRAWLERLAB_FIRMWARE_ELF, 5, 5, 64}, {CRAWLERLAB_FIRMWARE_10X10_ELF, 10, 10, 16}};
    for (const Image& image : images) {
        VirtualCrawlerOptions o = walking(proto::Exploration::Counter, 1);
        o.elf = image.elf;
        o.rows = image.rows;
        o.cols = image.cols;
        o.robotExploration = -1;  // the image's own default
        VirtualCrawler crawler;
        std::string error;
        ASSERT_TRUE(crawler.start(o, error)) << error;
        crawler.send(firmware_test::encode(proto::makeSetTelemetry(2, true)));
        ASSERT_TRUE(crawler.run(20));
        const uint16_t count = static_cast<uint16_t>(image.rows * image.cols * 4);
        crawler.send(firmware_test::encode(proto::makeReadTable(3, proto::TableId::Rewards, 0, count)));
        ASSERT_TRUE(crawler.run(1));
        EXPECT_FALSE(crawler.receive().empty());
        const int left = crawler.stackNeverUsed();
        std::printf("%dx%d: %d of %d bytes above .bss never used by the stack\n", image.rows, image.cols, left,
                    crawler.stackSpace());
        EXPECT_GE(left, image.atLeast) << image.rows << "x" << image.cols;
    }
}
