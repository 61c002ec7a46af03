// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/hal/fake/fake_hal.h"

#include <cstring>
#include <deque>

namespace crawlerlab {
namespace firmware {
namespace fake {
namespace {

struct FakeRobot {
    uint32_t millis = 0;
    int32_t encoder = 0;
    uint8_t dip = 0;
    uint16_t servo[2] = {1500, 1500};
    std::deque<uint8_t> rx, tx;
    std::deque<uint8_t> busOut, busIn;
    // A real transmit ring is small; a bounded one here lets tests see the firmware wait for it.
    size_t txCapacity = 4096;
    uint8_t eeprom[HAL_EEPROM_SIZE];
    uint32_t marks = 0;
    FakeRobot() { std::memset(eeprom, 0xFF, sizeof eeprom); }  // erased EEPROM reads 0xFF
};

FakeRobot robot;

}  // namespace

void reset(bool keepEeprom) {
    uint8_t saved[HAL_EEPROM_SIZE];
    std::memcpy(saved, robot.eeprom, sizeof saved);
    robot = FakeRobot();
    if (keepEeprom) std::memcpy(robot.eeprom, saved, sizeof saved);
}

void advanceMs(uint32_t ms) { robot.millis += ms; }
void addEncoderTicks(int32_t ticks) { robot.encoder += ticks; }
void setDipSwitches(uint8_t bits) { robot.dip = bits; }

void feedUart(const uint8_t* data, size_t length) { robot.rx.insert(robot.rx.end(), data, data + length); }

size_t takeUart(uint8_t* out, size_t capacity) {
    size_t n = 0;
    while (n < capacity && !robot.tx.empty()) {
        out[n++] = robot.tx.front();
        robot.tx.pop_front();
    }
    return n;
}

size_t pendingUartOutput() { return robot.tx.size(); }

size_t takeBus(uint8_t* out, size_t capacity) {
    size_t n = 0;
    while (n < capacity && !robot.busOut.empty()) {
        out[n++] = robot.busOut.front();
        robot.busOut.pop_front();
    }
    return n;
}

void feedBus(const uint8_t* data, size_t length) { robot.busIn.insert(robot.busIn.end(), data, data + length); }
uint16_t servoPulse(uint8_t servo) { return robot.servo[servo & 1]; }
uint8_t* eeprom() { return robot.eeprom; }
uint32_t markCount() { return robot.marks; }

}  // namespace fake
}  // namespace firmware
}  // namespace crawlerlab

using crawlerlab::firmware::fake::robot;

extern "C" {

void hal_init(void) {}
uint32_t hal_millis(void) { return robot.millis; }

void hal_servo_set(uint8_t servo, uint16_t pulse_us) {
    if (pulse_us < HAL_SERVO_MIN_US) pulse_us = HAL_SERVO_MIN_US;
    if (pulse_us > HAL_SERVO_MAX_US) pulse_us = HAL_SERVO_MAX_US;
    robot.servo[servo & 1] = pulse_us;
}

int32_t hal_encoder_count(void) { return robot.encoder; }
uint8_t hal_dip_switches(void) { return robot.dip; }

bool hal_uart_read(uint8_t* byte) {
    if (robot.rx.empty()) return false;
    *byte = robot.rx.front();
    robot.rx.pop_front();
    return true;
}

bool hal_uart_write(uint8_t byte) {
    if (robot.tx.size() >= robot.txCapacity) return false;
    robot.tx.push_back(byte);
    return true;
}

uint16_t hal_uart_overruns(void) { return 0; }

void hal_eeprom_read(uint16_t address, void* data, uint16_t length) {
    if (address + length > HAL_EEPROM_SIZE) return;
    std::memcpy(data, robot.eeprom + address, length);
}

void hal_eeprom_write(uint16_t address, const void* data, uint16_t length) {
    if (address + length > HAL_EEPROM_SIZE) return;
    std::memcpy(robot.eeprom + address, data, length);
}

void hal_mark(bool active) {
    if (active) ++robot.marks;
}

// The fake's time only moves when the test says so; waiting would hang.
void hal_idle(void) {}

bool hal_bus_send(const uint8_t* data, uint8_t length) {
    if (length == 0 || length > HAL_BUS_MAX_PACKET) return false;
    robot.busOut.insert(robot.busOut.end(), data, data + length);
    return true;
}

// The packet is on the line at once: the test's servos see it at the next tick.
bool hal_bus_sending(void) { return false; }

bool hal_bus_read(uint8_t* byte) {
    if (robot.busIn.empty()) return false;
    *byte = robot.busIn.front();
    robot.busIn.pop_front();
    return true;
}

void hal_bus_discard_input(void) { robot.busIn.clear(); }

}  // extern "C"
