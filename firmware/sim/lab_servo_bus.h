// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The virtual lab crawler's servo bus: two simulated AX-12s (arm ID 1, hand
// ID 2) on the ATmega644P's USART1 in simavr, behind the board's half-duplex
// buffer. A byte the firmware sends reaches the servos only while the
// direction pin (PD6) is high; a servo's answer reaches USART1's receiver only
// while it is low, as the buffer would pass it. Answers follow the servo's
// Return Delay Time after the instruction's last byte.
#include <cstdint>
#include <memory>

#include "firmware/sim/ax12_servo.h"

struct avr_t;
struct avr_irq_t;

namespace crawlerlab {
namespace firmware {

struct BusStats {
    uint64_t bytesToServos = 0;
    uint64_t bytesFromServos = 0;
    uint64_t answers = 0;
    uint64_t lostToServos = 0;    ///< sent while the buffer was turned to receive
    uint64_t lostFromServos = 0;  ///< answered while the buffer was still turned to transmit
    double busyMicroseconds = 0;  ///< the line's time: bytes at 10 us each and the answers' return delays
};

class LabServoBus {
public:
    static const int kServos = 2;

    /** Attaches to `avr`'s USART1 and PD6; `clock` is the MCU's frequency. */
    LabServoBus(avr_t* avr, uint32_t clock, const Ax12Physics& physics);
    LabServoBus(const LabServoBus&) = delete;
    LabServoBus& operator=(const LabServoBus&) = delete;

    /** Moves the servos by `seconds` under the external torques on their horns (N m, towards higher positions). */
    void update(double seconds, const double loadNm[kServos]);

    Ax12Servo& servo(int k) { return *servos_[k]; }
    const Ax12Servo& servo(int k) const { return *servos_[k]; }
    /** A test's hand on a joint: `Nm` against any motion of servo `k` (0 lets go). */
    void resist(int k, double Nm) { resist_[k] = Nm; }
    const BusStats& stats() const { return stats_; }

private:
    static void onUartOutput(avr_irq_t* irq, uint32_t value, void* self);
    static void onDirection(avr_irq_t* irq, uint32_t value, void* self);
    static uint64_t onAnswerByte(avr_t* avr, uint64_t when, void* self);
    double microseconds(uint64_t cycle) const { return cycle * 1e6 / clock_; }
    void scheduleAnswers();

    avr_t* avr_;
    uint32_t clock_;
    avr_irq_t* uartInput_ = nullptr;
    std::unique_ptr<Ax12Servo> servos_[kServos];
    double resist_[kServos] = {0, 0};
    bool transmit_ = false;  ///< the direction pin
    bool answerScheduled_ = false;
    uint64_t byteCycles_;
    BusStats stats_;
};

}  // namespace firmware
}  // namespace crawlerlab
