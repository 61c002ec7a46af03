// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The host's RobotLink against the firmware's logic built as it was before the
// CRC-32 frame check (CRAWLER_LINK_CRC32=0, on the fake HAL): such a robot
// refuses the Hello's offer, the host asks again without it and the whole
// session runs on the CRC-16.
#include <gtest/gtest.h>

#include "firmware/app/robot.h"
#include "firmware/hal/fake/fake_hal.h"
#include "firmware/hal/hal.h"
#include "robotlink/robot_link.h"

using namespace crawlerlab;
namespace fake = crawlerlab::firmware::fake;
namespace proto = crawlerlab::core::protocol;

namespace {

/** RobotLink's bytes into the fake HAL's UART; the robot polls once per simulated millisecond. */
class FakeHalTransport : public robot::RobotTransport {
public:
    explicit FakeHalTransport(firmware::Robot& robot) : robot_(robot) {}
    bool write(const uint8_t* data, size_t length) override {
        fake::feedUart(data, length);
        return true;
    }
    bool read(std::vector<uint8_t>& out, int timeoutMs) override {
        for (int ms = 0; ms < timeoutMs; ++ms) {
            robot_.poll();
            fake::advanceMs(1);
            const size_t pending = fake::pendingUartOutput();
            if (pending == 0) continue;
            const size_t at = out.size();
            out.resize(at + pending);
            out.resize(at + fake::takeUart(out.data() + at, pending));
            return true;
        }
        return true;
    }
    double nowMs() const override { return static_cast<double>(hal_millis()); }

private:
    firmware::Robot& robot_;
};

}  // namespace

TEST(OldFirmwareLink, TheHostFallsBackToTheCrc16AndTheSessionWorks) {
    static_assert(!firmware::kLinkCrc32, "this test runs on the firmware built without the CRC-32");
    fake::reset();
    firmware::Robot robot;
    robot.begin();
    FakeHalTransport transport(robot);
    robot::RobotLink link(transport);

    const proto::HelloInfo h = link.hello();
    EXPECT_EQ(h.capabilities & proto::CapCrc32, 0) << "an old robot does not announce the CRC-32";
    // What an old robot has besides: on-board learning, telemetry, remote steps, EEPROM and the counter rule.
    EXPECT_EQ(h.capabilities, 0x1F | (firmware::kCounterExploration ? proto::CapExploration : 0));
    EXPECT_EQ(link.frameCheck(), proto::FrameCheck::Crc16);
    EXPECT_EQ(link.stats().naks, 1u) << "the offer is refused once (BadLength), then the plain Hello answered";

    // Commands, a table write and a read, all on the CRC-16 the robot checks.
    link.setParameter(proto::MessageType::SetGamma, proto::toQ15(0.75f));
    EXPECT_EQ(link.status().gamma, proto::toQ15(0.75f));
    std::vector<uint8_t> rewards(link.tableSize(proto::TableId::Rewards) * 2);
    for (size_t i = 0; i < rewards.size(); ++i) rewards[i] = static_cast<uint8_t>(i * 7 + 1);
    link.writeTable(proto::TableId::Rewards, rewards);
    EXPECT_EQ(link.readTable(proto::TableId::Rewards), rewards);
    EXPECT_EQ(robot.linkCounters().badCrc, 0u) << "after the fallback no frame reached the robot with the CRC-32";
    EXPECT_EQ(link.stats().framesBad, 0u);
}

TEST(OldFirmwareLink, AnOldHostThatOffersNothingIsAnsweredAtOnce) {
    fake::reset();
    firmware::Robot robot;
    robot.begin();
    FakeHalTransport transport(robot);
    robot::LinkOptions options;
    options.offerCrc32 = false;
    robot::RobotLink link(transport, options);
    EXPECT_EQ(link.hello().capabilities, 0x1F | (firmware::kCounterExploration ? proto::CapExploration : 0));
    EXPECT_EQ(link.stats().naks, 0u);
    EXPECT_EQ(link.frameCheck(), proto::FrameCheck::Crc16);
    EXPECT_EQ(link.readCounter(), 0);
}
