// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The firmware's side of the frame check (on the fake HAL): it answers a Hello
// with the check the Hello came with, adds the CRC-32 after one that offered
// it, then drops CRC-16-only frames (a CRC-16 Hello included), and a plain
// Hello sent with the CRC-32 returns it to the CRC-16.
#include <gtest/gtest.h>

#include "firmware/app/robot.h"
#include "firmware/hal/fake/fake_hal.h"
#include "firmware_test_support.h"

using namespace crawlerlab;
namespace fake = crawlerlab::firmware::fake;
namespace proto = crawlerlab::core::protocol;

namespace {

class FrameCheckFixture : public ::testing::Test {
protected:
    void SetUp() override {
        fake::reset();
        robot_.reset(new firmware::Robot());
        robot_->begin();
    }

    /** Sends `m` with `check`; the messages the robot answered, decoded with `replyCheck`. */
    std::vector<proto::Message> exchange(const proto::Message& m, proto::FrameCheck check,
                                         proto::FrameCheck replyCheck) {
        std::vector<uint8_t> wire(proto::kMaxWireSize);
        wire.resize(proto::encodeMessage(m, wire.data(), wire.size(), check));
        fake::feedUart(wire.data(), wire.size());
        for (int ms = 0; ms < 5; ++ms) {
            robot_->poll();
            fake::advanceMs(1);
        }
        std::vector<uint8_t> out(fake::pendingUartOutput());
        out.resize(fake::takeUart(out.data(), out.size()));
        uint8_t buffer[proto::kMaxBodySize];
        proto::FrameDecoder decoder(buffer, sizeof buffer);
        decoder.setCheck(replyCheck);
        std::vector<proto::Message> replies;
        for (uint8_t b : out) {
            proto::Message r;
            if (decoder.push(b) && proto::parseMessage(decoder.frame(), r) == proto::Status::Ok) replies.push_back(r);
        }
        return replies;
    }

    std::unique_ptr<firmware::Robot> robot_;
};

const proto::FrameCheck kCrc16 = proto::FrameCheck::Crc16, kCrc32 = proto::FrameCheck::Crc32;

}  // namespace

TEST_F(FrameCheckFixture, TheRobotSwitchesAfterTheHelloThatOfferedTheCrc32) {
    auto r = exchange(proto::makeHello(1, proto::OfferCrc32), kCrc16, kCrc16);
    ASSERT_EQ(r.size(), 1u) << "the answer still has the CRC-16";
    EXPECT_NE(r[0].hello.capabilities & proto::CapCrc32, 0);
    // From now on a frame with the CRC-16 alone is damage to it, and its answers end in the CRC-16 and the CRC-32.
    // (A CRC-16 frame of up to 3 payload bytes is too short for both checks; ReadTable's 5 fail them.)
    const uint32_t badBefore = robot_->linkCounters().badCrc;
    EXPECT_TRUE(exchange(proto::makeReadTable(2, proto::TableId::Values, 0, 1), kCrc16, kCrc16).empty());
    EXPECT_EQ(robot_->linkCounters().badCrc, badBefore + 1);
    const uint32_t shortBefore = robot_->linkCounters().tooShort;
    EXPECT_TRUE(exchange(proto::makeCommand(proto::MessageType::ReadCounter, 2), kCrc16, kCrc16).empty());
    EXPECT_EQ(robot_->linkCounters().tooShort, shortBefore + 1);
    EXPECT_TRUE(exchange(proto::makeHello(3, 0), kCrc16, kCrc16).empty()) << "a CRC-16 Hello is dropped too";
    r = exchange(proto::makeCommand(proto::MessageType::ReadCounter, 4), kCrc32, kCrc32);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].type, proto::MessageType::ReadCounter);
    EXPECT_TRUE(exchange(proto::makeCommand(proto::MessageType::ReadCounter, 5), kCrc32, kCrc16).empty())
        << "the answer is not a CRC-16 frame";
    // A plain Hello (with the check in use) is answered with it, and returns the robot to the CRC-16.
    r = exchange(proto::makeHello(6, 0), kCrc32, kCrc32);
    ASSERT_EQ(r.size(), 1u);
    r = exchange(proto::makeCommand(proto::MessageType::ReadCounter, 7), kCrc16, kCrc16);
    ASSERT_EQ(r.size(), 1u);
}

TEST_F(FrameCheckFixture, TheSameHelloWithTheOtherCheckIsAnsweredAnewNotReplayed) {
    // A new host's attempts alternate: the same Hello (same sequence number, same CRC-16) first with the
    // CRC-16, then with both checks. The robot must not replay the first answer, which has the CRC-16 alone.
    ASSERT_EQ(exchange(proto::makeHello(1, proto::OfferCrc32), kCrc16, kCrc16).size(), 1u);
    auto r = exchange(proto::makeHello(1, proto::OfferCrc32), kCrc32, kCrc32);
    ASSERT_EQ(r.size(), 1u) << "answered with both checks";
    EXPECT_EQ(r[0].type, proto::MessageType::Hello);
    // A retry with the check in use (answered from the cache) has that check too.
    r = exchange(proto::makeHello(1, proto::OfferCrc32), kCrc32, kCrc32);
    ASSERT_EQ(r.size(), 1u);
}

TEST_F(FrameCheckFixture, AnOfferWithoutTheCrc32BitKeepsTheCrc16) {
    // Bits this firmware does not know (a later check) are no reason to switch, nor to refuse.
    auto r = exchange(proto::makeHello(1, 0xFE), kCrc16, kCrc16);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_FALSE(r[0].isNak());
    r = exchange(proto::makeCommand(proto::MessageType::ReadCounter, 2), kCrc16, kCrc16);
    ASSERT_EQ(r.size(), 1u);
}
