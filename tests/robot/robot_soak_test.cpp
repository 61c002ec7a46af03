// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A soak of the robot panel's monitoring: the link the panel's RobotMonitor
// runs on its worker thread (RobotLink), on the virtual crawler at full
// simulated speed, 1 % of the bytes dropped and 1 % corrupted each way. The
// robot learns on board; every refresh stops it, reads status, counter, R and
// V over the noisy line, then reads R and V again over a clean line (the
// robot's true tables) and compares, and lets it walk on for the panel's two
// seconds. CRAWLERLAB_SOAK_SECONDS sets the simulated time (scripts/soak.sh:
// an hour; the suite: 60 s). The process's VmRSS after the warm-up (a tenth of
// the run) and at the end must differ by less than 5 %.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "firmware/sim/virtual_crawler.h"
#include "robotlink/robot_link.h"
#include "tests/robot/sim_transport.h"
#include "tests/support/resident_memory.h"

namespace crawlerlab::robot {
namespace {

using crawlerlab::robot::testing::SimTransport;
using crawlerlab::testing::residentKb;

const double kDrop = 0.01, kCorrupt = 0.01;

double soakSeconds() {
    const char* text = std::getenv("CRAWLERLAB_SOAK_SECONDS");
    return text ? std::atof(text) : 60.0;
}

struct Figures {
    int refreshes = 0, tablesChecked = 0, tablesWrong = 0, reconnects = 0, naks = 0;
};

}  // namespace

TEST(RobotSoak, MonitoringUnderNoiseNeverAppliesACorruptedTableAndHoldsItsMemory) {
    const double seconds = soakSeconds();
    ASSERT_GT(seconds, 0) << "CRAWLERLAB_SOAK_SECONDS must be a positive number of simulated seconds";
    firmware::VirtualCrawler crawler;
    firmware::VirtualCrawlerOptions o;
    o.elf = CRAWLERLAB_FIRMWARE_ELF;
    o.dropRate = kDrop;
    o.corruptRate = kCorrupt;
    o.noiseSeed = 20261218;
    std::string error;
    ASSERT_TRUE(crawler.start(o, error)) << error;
    ASSERT_TRUE(crawler.run(0.2));
    SimTransport transport(crawler);
    RobotLink link(transport);
    Figures f;
    long warmKb = -1;

    // The panel reconnects when the link is lost: Hello until one is answered, then walking again.
    auto session = [&] {
        for (int attempt = 0;; ++attempt) {
            ASSERT_LT(attempt, 20) << "no Hello answered in 20 tries at " << crawler.seconds() << " s";
            try {
                link.hello();
                link.setTelemetry(true);
                link.simple(proto::MessageType::StartWalking);
                return;
            } catch (const LinkError& e) {
                ASSERT_EQ(e.kind, LinkError::Kind::Disconnected) << e.what();
                ++f.reconnects;
            }
        }
    };
    session();
    while (crawler.seconds() < seconds && !HasFatalFailure()) {
        try {
            link.simple(proto::MessageType::StopWalking);
            proto::StepReport step;
            while (link.nextTelemetry(step, 300)) {
                // the last move ends and is learned from; its telemetry comes in the meantime
            }
            link.status();
            link.readCounter();
            const std::vector<uint8_t> rewards = link.readTable(proto::TableId::Rewards);
            const std::vector<uint8_t> values = link.readTable(proto::TableId::Values);
            ++f.refreshes;
            crawler.setNoise(0, 0);
            const std::vector<uint8_t> trueRewards = link.readTable(proto::TableId::Rewards);
            const std::vector<uint8_t> trueValues = link.readTable(proto::TableId::Values);
            crawler.setNoise(kDrop, kCorrupt);
            f.tablesChecked += 2;
            f.tablesWrong += (rewards != trueRewards) + (values != trueValues);
            EXPECT_EQ(rewards, trueRewards) << "R downloaded at " << crawler.seconds() << " s";
            EXPECT_EQ(values, trueValues) << "V downloaded at " << crawler.seconds() << " s";
            link.simple(proto::MessageType::StartWalking);
            const double until = crawler.seconds() + 2.0;  // the panel's refresh period
            while (crawler.seconds() < until) link.nextTelemetry(step, 100);
        } catch (const LinkError& e) {
            crawler.setNoise(kDrop, kCorrupt);
            if (e.kind == LinkError::Kind::Nak) {
                ++f.naks;  // e.g. Busy: the panel shows it and goes on
                continue;
            }
            ASSERT_EQ(e.kind, LinkError::Kind::Disconnected) << e.what();
            ++f.reconnects;
            if (std::getenv("CRAWLERLAB_SOAK_VERBOSE")) std::printf("%.1f s: %s\n", crawler.seconds(), e.what());
            session();
        }
        if (warmKb < 0 && crawler.seconds() >= seconds / 10) warmKb = residentKb();
    }
    const long endKb = residentKb();
    const LinkStats s = link.stats();
    const double growth = warmKb > 0 ? 100.0 * (endKb - warmKb) / warmKb : 0;
    std::printf(
        "soak: %.0f simulated s, %d refreshes, %d tables checked, %d wrong, %d reconnects, %d NAKs; "
        "frames good %llu bad %llu retried %llu; telemetry %llu (%llu lost); VmRSS %ld kB after warm-up, "
        "%ld kB at the end (%+.2f %%)\n",
        crawler.seconds(), f.refreshes, f.tablesChecked, f.tablesWrong, f.reconnects, f.naks,
        static_cast<unsigned long long>(s.framesGood), static_cast<unsigned long long>(s.framesBad),
        static_cast<unsigned long long>(s.framesRetried), static_cast<unsigned long long>(s.telemetry),
        static_cast<unsigned long long>(s.telemetryLost), warmKb, endKb, growth);
    EXPECT_EQ(f.tablesWrong, 0);
    // At this noise a table read fails now and then after every retry (the panel reconnects); many get through:
    // one in 23 s over an hour with both frame checks (docs/testing.md), so at least one a minute.
    EXPECT_GE(f.refreshes, static_cast<int>(seconds / 60)) << "the noisy link still carries the refreshes";
    EXPECT_GT(s.framesBad, 0u) << "the noise reached the decoder";
    ASSERT_GT(warmKb, 0) << "no VmRSS in /proc/self/status";
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed blocks in its quarantine (up to 256 MB) so that late uses are caught: the
    // resident size grows by design there, and its LeakSanitizer checks at exit what this bound checks here.
    std::printf("soak: the memory bound is checked in the build without AddressSanitizer\n");
#else
    EXPECT_LT(growth, 5.0) << "memory grew after the warm-up";
#endif
}

}  // namespace crawlerlab::robot
