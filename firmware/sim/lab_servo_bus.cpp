// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/lab_servo_bus.h"

#include <cmath>

#include "firmware/app/lab_joint_map.h"

extern "C" {
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
}

namespace crawlerlab {
namespace firmware {

LabServoBus::LabServoBus(avr_t* avr, uint32_t clock, const Ax12Physics& physics)
    // simavr counts 11 bits per 8N1 byte (it always adds a parity bit): the answers are paced as its receiver
    // takes them, 11 us at 1 Mbps, so that its input queue never overflows.
    : avr_(avr), clock_(clock), byteCycles_(clock / 1000000 * 11) {
    servos_[0].reset(new Ax12Servo(kArmServoId, physics));
    servos_[1].reset(new Ax12Servo(kHandServoId, physics));
    uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('1'), &flags);
    flags &= ~(AVR_UART_FLAG_POLL_SLEEP | AVR_UART_FLAG_STDIO);
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('1'), &flags);
    uartInput_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_OUTPUT), onUartOutput, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('D'), IOPORT_IRQ_PIN6), onDirection, this);
}

void LabServoBus::onDirection(avr_irq_t*, uint32_t value, void* param) {
    static_cast<LabServoBus*>(param)->transmit_ = value != 0;
}

void LabServoBus::onUartOutput(avr_irq_t*, uint32_t value, void* param) {
    auto* self = static_cast<LabServoBus*>(param);
    if (!self->transmit_) {
        ++self->stats_.lostToServos;  // the buffer is turned to receive: the byte never reaches the line
        return;
    }
    ++self->stats_.bytesToServos;
    self->stats_.busyMicroseconds += Ax12Servo::kByteMicroseconds;
    // simavr raises the byte when UDR1 is written; it is on the line for one byte time after that.
    const double end = self->microseconds(self->avr_->cycle + self->byteCycles_);
    for (auto& s : self->servos_) {
        const bool was = s->answering();
        s->receive(static_cast<uint8_t>(value), end);
        if (!was && s->answering()) {
            ++self->stats_.answers;
            self->stats_.busyMicroseconds += 2.0 * s->byte(core::ax12::ReturnDelayTime);
        }
    }
    self->scheduleAnswers();
}

void LabServoBus::scheduleAnswers() {
    if (answerScheduled_) return;
    for (auto& s : servos_)
        if (s->answering()) {
            answerScheduled_ = true;
            avr_cycle_timer_register(avr_, byteCycles_, onAnswerByte, this);
            return;
        }
}

uint64_t LabServoBus::onAnswerByte(avr_t*, uint64_t when, void* param) {
    auto* self = static_cast<LabServoBus*>(param);
    const double now = self->microseconds(when);
    bool pending = false;
    for (auto& s : self->servos_) {
        uint8_t byte;
        double at;
        if (s->nextByte(now, byte, at)) {
            ++self->stats_.bytesFromServos;
            self->stats_.busyMicroseconds += Ax12Servo::kByteMicroseconds;
            if (self->transmit_)
                ++self->stats_.lostFromServos;  // the buffer still drives the line: the receiver never sees it
            else
                avr_raise_irq(self->uartInput_, byte);
            pending = pending || s->answering();
            break;  // one byte per byte time on the line
        }
        pending = pending || s->answering();
    }
    for (auto& s : self->servos_) pending = pending || s->answering();
    if (!pending) {
        self->answerScheduled_ = false;
        return 0;
    }
    return when + self->byteCycles_;
}

void LabServoBus::update(double seconds, const double loadNm[kServos]) {
    for (int k = 0; k < kServos; ++k) servos_[k]->update(seconds, loadNm[k], resist_[k], servos_[1 - k]->current());
}

}  // namespace firmware
}  // namespace crawlerlab
