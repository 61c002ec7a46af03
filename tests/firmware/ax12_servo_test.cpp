// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The simulated AX-12 (firmware/sim/ax12_servo.h) against the ROBOTIS
// e-Manual: its answers to the Protocol 1.0 page's examples byte for byte, the
// Status Return Level, the Return Delay Time, the error bits, REG_WRITE and
// ACTION, SYNC_WRITE; and its motion against the AX-12A's data (59 rpm at 12 V)
// and the holding torque (a load beyond it stalls the servo, the overload
// error follows and the alarm shutdown takes the torque).
#include "firmware/sim/ax12_servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/dynamixel/ax12_control_table.h"
#include "core/dynamixel/dynamixel_packet.h"

using crawlerlab::firmware::Ax12Physics;
using crawlerlab::firmware::Ax12Servo;
namespace dxl = crawlerlab::core::dynamixel;
namespace ax12 = crawlerlab::core::ax12;
using Bytes = std::vector<uint8_t>;

namespace {

/** Sends `packet` at time `us` (its last byte ending then) and returns the whole answer with its first byte's time. */
Bytes ask(Ax12Servo& s, const Bytes& packet, double us = 0, double* firstAt = nullptr) {
    for (uint8_t b : packet) s.receive(b, us);
    Bytes answer;
    uint8_t byte;
    double at;
    bool first = true;
    while (s.nextByte(us + 10000, byte, at)) {
        if (first && firstAt) *firstAt = at;
        first = false;
        answer.push_back(byte);
    }
    return answer;
}

Bytes write(uint8_t id, uint8_t address, const Bytes& data, bool registered = false) {
    uint8_t out[64];
    return Bytes(out,
                 out + dxl::writeWrite(out, sizeof out, id, address, data.data(), uint8_t(data.size()), registered));
}

Bytes read(uint8_t id, uint8_t address, uint8_t length) {
    uint8_t out[16];
    return Bytes(out, out + dxl::writeRead(out, sizeof out, id, address, length));
}

Bytes status(uint8_t id, uint8_t error, const Bytes& parameters = {}) {
    uint8_t out[64];
    return Bytes(out,
                 out + dxl::writePacket(out, sizeof out, id, error, parameters.data(), uint8_t(parameters.size())));
}

void enableTorque(Ax12Servo& s) {
    ask(s, write(s.id(), ax12::TorqueEnable, {1}));
}

/**
 * Seconds until the servo reports Moving = 0 after a goal (or, with `within`, stands that close to it), in 1 ms
 * steps under `loadNm`.
 */
double timeToGoal(Ax12Servo& s, uint16_t goal, double loadNm = 0, double within = 0) {
    ask(s, write(s.id(), ax12::GoalPosition, {uint8_t(goal & 0xFF), uint8_t(goal >> 8)}));
    double t = 0;
    auto there = [&] { return within > 0 ? std::fabs(s.position() - goal) <= within : !s.byte(ax12::Moving); };
    while (!there() && t < 5) {
        s.update(0.001, loadNm, 0, 0);
        t += 0.001;
    }
    return t;
}

}  // namespace

TEST(Ax12Servo, ItAnswersTheManualsPingAndReadExamples) {
    Ax12Physics warm;
    warm.ambientCelsius = 32;  // the e-Manual's Read example answers Present Temperature 32 (0x20)
    Ax12Servo s(1, warm);
    EXPECT_EQ(ask(s, {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}), (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
    EXPECT_EQ(ask(s, {0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC}),
              (Bytes{0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB}));
    // Reg Write of Goal Position 500, answered "no error"; the goal moves only with Action.
    EXPECT_EQ(ask(s, {0xFF, 0xFF, 0x01, 0x05, 0x04, 0x1E, 0xF4, 0x01, 0xE2}),
              (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
    EXPECT_EQ(s.byte(ax12::Registered), 1);
    EXPECT_NE(s.word(ax12::GoalPosition), 500);
    EXPECT_TRUE(ask(s, {0xFF, 0xFF, 0xFE, 0x02, 0x05, 0xFA}).empty());  // Action to all: no answer
    EXPECT_EQ(s.word(ax12::GoalPosition), 500);
    EXPECT_EQ(s.byte(ax12::Registered), 0);
}

TEST(Ax12Servo, TheManualsSyncWriteSetsGoalAndSpeedOfBothServos) {
    Ax12Servo a(0), b(1);
    const Bytes sync = {0xFF, 0xFF, 0xFE, 0x0E, 0x83, 0x1E, 0x04, 0x00, 0x10,
                        0x00, 0x50, 0x01, 0x01, 0x20, 0x02, 0x60, 0x03, 0x67};
    EXPECT_TRUE(ask(a, sync).empty());
    EXPECT_TRUE(ask(b, sync).empty());
    EXPECT_EQ(a.word(ax12::GoalPosition), 0x010);
    EXPECT_EQ(a.word(ax12::MovingSpeed), 0x150);
    EXPECT_EQ(b.word(ax12::GoalPosition), 0x220);
    EXPECT_EQ(b.word(ax12::MovingSpeed), 0x360);
}

TEST(Ax12Servo, ASyncWriteEntryCutShortIsIgnored) {
    // Goal Position (2 bytes) for ID 2 = 0x0100, then ID 1 with one byte only: its second byte would be the
    // checksum 0x03 (the packet's checksum is hand-computed: ~(FE+09+83+1E+02+02+00+01+01+4E) = 0x03).
    Ax12Servo one(1), two(2);
    const uint16_t before = one.word(ax12::GoalPosition);
    const Bytes sync = {0xFF, 0xFF, 0xFE, 0x09, 0x83, 0x1E, 0x02, 0x02, 0x00, 0x01, 0x01, 0x4E, 0x03};
    EXPECT_TRUE(ask(one, sync).empty());
    EXPECT_TRUE(ask(two, sync).empty());
    EXPECT_EQ(one.word(ax12::GoalPosition), before);
    EXPECT_EQ(two.word(ax12::GoalPosition), 0x0100);
}

TEST(Ax12Servo, TheStatusReturnLevelDecidesWhatIsAnswered) {
    Ax12Servo s(3);
    EXPECT_EQ(ask(s, write(3, ax12::Led, {1})).size(), 6u);  // level 2 from the factory: a write is answered
    ask(s, write(3, ax12::StatusReturnLevel, {1}));
    EXPECT_TRUE(ask(s, write(3, ax12::Led, {0})).empty());
    EXPECT_EQ(ask(s, read(3, ax12::Led, 1)), status(3, 0, {0}));
    ask(s, write(3, ax12::StatusReturnLevel, {0}));
    EXPECT_TRUE(ask(s, read(3, ax12::Led, 1)).empty());
    uint8_t ping[6];
    dxl::writePing(ping, sizeof ping, 3);
    EXPECT_EQ(ask(s, Bytes(ping, ping + 6)), status(3, 0));              // PING whatever the level
    EXPECT_TRUE(ask(s, read(dxl::kBroadcastId, ax12::Led, 1)).empty());  // nothing answers the broadcast ID
    EXPECT_TRUE(ask(s, read(4, ax12::Led, 1)).empty());                  // nor another servo's packet
}

TEST(Ax12Servo, TheAnswerFollowsTheReturnDelayTime) {
    Ax12Servo s(1);
    double at = 0;
    ask(s, read(1, ax12::Id, 1), 1000, &at);
    EXPECT_DOUBLE_EQ(at, 1000 + 500);  // factory 250: 500 us
    ask(s, write(1, ax12::ReturnDelayTime, {5}), 2000);
    ask(s, read(1, ax12::Id, 1), 3000, &at);
    EXPECT_DOUBLE_EQ(at, 3000 + 10);
}

TEST(Ax12Servo, EachErrorBitComesFromItsCause) {
    Ax12Servo s(1);
    EXPECT_EQ(ask(s, read(1, 40, 11)), status(1, dxl::ErrorRange));                             // beyond address 49
    EXPECT_EQ(ask(s, write(1, ax12::GoalPosition, {0x00, 0x04})), status(1, dxl::ErrorRange));  // 1024
    EXPECT_EQ(ask(s, write(1, ax12::PresentPosition, {0, 0})), status(1, dxl::ErrorRange));     // read-only
    ask(s, write(1, ax12::CcwAngleLimit, {0x00, 0x03}));                                        // 768
    EXPECT_EQ(ask(s, write(1, ax12::GoalPosition, {0x00, 0x03})), status(1, 0));
    EXPECT_EQ(ask(s, write(1, ax12::GoalPosition, {0x01, 0x03})), status(1, dxl::ErrorAngleLimit));
    EXPECT_EQ(s.word(ax12::GoalPosition), 768);
    EXPECT_EQ(ask(s, {0xFF, 0xFF, 0x01, 0x02, 0x05, 0xF7}), status(1, dxl::ErrorInstruction));  // Action, nothing
    EXPECT_EQ(ask(s, {0xFF, 0xFF, 0x01, 0x02, 0x42, 0xBA}), status(1, dxl::ErrorInstruction));  // no such instruction
    Bytes damaged = read(1, ax12::Id, 1);
    damaged.back() ^= 1;
    EXPECT_EQ(ask(s, damaged), status(1, dxl::ErrorChecksum));
    Ax12Physics low;
    low.supplyVolts = 5.5;  // below Min Voltage Limit 6.0 V
    Ax12Servo starved(1, low);
    EXPECT_EQ(ask(starved, read(1, ax12::Id, 1)), status(1, dxl::ErrorInputVoltage, {1}));
}

TEST(Ax12Servo, ItMovesAtTheNoLoadSpeedOfTheData) {
    Ax12Physics p;
    p.supplyVolts = 12;
    p.supplyResistanceOhms = 0;
    Ax12Servo s(1, p);
    enableTorque(s);
    ask(s, write(1, ax12::CwComplianceSlope, {2, 2}));  // the steepest slope: next to no creep at the goal
    // 60 degrees (204.8 units) at 59 rpm: (60 / 360) / (59 / 60) s = 0.1695 s.
    EXPECT_NEAR(timeToGoal(s, 512 + 205), 0.1695, 0.006);
    // Moving Speed 300 is about 33.3 rpm (e-Manual, "Moving Speed"): the same 60 degrees in 0.300 s.
    ask(s, write(1, ax12::MovingSpeed, {0x2C, 0x01}));
    EXPECT_NEAR(timeToGoal(s, 512), 0.300, 0.01);
    // Torque off: a goal does not move it.
    ask(s, write(1, ax12::TorqueEnable, {0}));
    EXPECT_GE(timeToGoal(s, 700), 5.0);
}

TEST(Ax12Servo, ALoadSlowsItAndOneBeyondTheHoldingTorqueStallsIt) {
    Ax12Physics p;
    p.supplyVolts = 12;
    p.supplyResistanceOhms = 0;
    Ax12Servo free(1, p), loaded(1, p), held(1, p);
    for (Ax12Servo* s : {&free, &loaded, &held}) enableTorque(*s);
    // A torque of 0.585 N m against the motion, half the holding torque: half the speed (timed to 40 units short
    // of the goal, before the compliance slope).
    const double t0 = timeToGoal(free, 700, 0, 40);
    const double t1 = timeToGoal(loaded, 700, -0.585, 40);
    EXPECT_NEAR(t1 / t0, 2.0, 0.1);
    // Where its torque inside the slope no longer beats the load, it stops short: Moving 1, Present Speed 0.
    for (int ms = 0; ms < 500; ++ms) loaded.update(0.001, -0.585, 0, 0);
    EXPECT_EQ(loaded.byte(ax12::Moving), 1);
    EXPECT_EQ(loaded.word(ax12::PresentSpeed), 0);
    EXPECT_NEAR(loaded.position(), 700 - 17, 1);  // margin 1 + half of slope 32
    // It holds that load and says so: "512 ... CCW about 50 %" (e-Manual, "Present Load"); the load pushes
    // towards lower positions, so the servo pushes counter-clockwise (bit 10 clear).
    EXPECT_NEAR(ax12::signedLoad(loaded.word(ax12::PresentLoad)), 512, 2);
    // 1.3 N m against it: it does not move, reports overload after 0.1 s, and the alarm shutdown (factory 36)
    // sets Torque Limit to 0 until it is written again.
    ask(held, write(1, ax12::GoalPosition, {0xBC, 0x02}));
    for (int ms = 0; ms < 90; ++ms) held.update(0.001, -1.3, 0, 0);
    EXPECT_NEAR(held.position(), 512, 0.5);
    EXPECT_EQ(ask(held, read(1, ax12::Id, 1))[4] & dxl::ErrorOverload, 0);
    for (int ms = 0; ms < 20; ++ms) held.update(0.001, -1.3, 0, 0);
    EXPECT_EQ(held.word(ax12::TorqueLimit), 0);
    EXPECT_EQ(ask(held, read(1, ax12::Id, 1)), status(1, dxl::ErrorOverload, {1}));
    held.update(0.001, 0, 0, 0);  // the load gone, the error stays until the torque comes back
    EXPECT_EQ(ask(held, read(1, ax12::Id, 1))[4], dxl::ErrorOverload);
    ask(held, write(1, ax12::TorqueLimit, {0xFF, 0x03}));
    EXPECT_EQ(ask(held, read(1, ax12::Id, 1)), status(1, 0, {1}));
    EXPECT_LT(timeToGoal(held, 700), 0.35);
}

TEST(Ax12Servo, UnpluggedItIsSilentAndPluggedInAgainItHasPoweredOn) {
    Ax12Servo s(2);
    ask(s, write(2, ax12::ReturnDelayTime, {5}));
    enableTorque(s);
    s.setPowered(false);
    EXPECT_TRUE(ask(s, read(2, ax12::Id, 1)).empty());
    s.setPowered(true);
    EXPECT_EQ(s.byte(ax12::ReturnDelayTime), 5);  // the EEPROM area stays
    EXPECT_EQ(s.byte(ax12::TorqueEnable), 0);     // the RAM area is as at power-on
    EXPECT_EQ(ask(s, read(2, ax12::Id, 1)), status(2, 0, {2}));
}
