// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/virtual_crawler.h"

#include <cmath>
#include <cstdlib>

extern "C" {
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_elf.h>
}

namespace crawlerlab {
namespace firmware {

namespace {

const uint32_t kClock = 16000000;
const uint64_t kModelPeriod = kClock / 4000;         // 250 us: a servo moves 0.6 us of pulse width per tick
const uint64_t kEncoderHalfPeriod = kClock / 40000;  // 25 us high, 25 us low: up to 20 000 counts/s
const uint64_t kUartByteCycles = kClock / 1920;      // 10 bits (8N1) at 19200 baud

// Timer1 of the ATmega32 in data space (I/O address + 0x20; datasheet "Register Summary"). The simulator plays
// the servos, which see the PWM pins; reading the compare registers is the same as timing the pulses.
const uint16_t kTccr1a = 0x4F, kTccr1b = 0x4E, kOcr1aL = 0x4A, kOcr1bL = 0x48;
const uint8_t kCom1a1 = 1 << 7, kCom1b1 = 1 << 5;
const double kPrescaler[8] = {0, 1, 8, 64, 256, 1024, 0, 0};

// What elf_read_firmware() mallocs into an elf_firmware_t is the caller's: simavr has no function to free it,
// and avr_load_firmware() copies the flash, EEPROM and fuses into the MCU and keeps no pointer to them or to
// the symbols. Without this, every start leaked the image (LeakSanitizer, scripts/sanitize.sh).
struct ElfImage {
    elf_firmware_t firmware = {};
    ElfImage() = default;
    ElfImage(const ElfImage&) = delete;
    ElfImage& operator=(const ElfImage&) = delete;
    ~ElfImage() {
        std::free(firmware.flash);
        std::free(firmware.eeprom);
        std::free(firmware.fuse);
        std::free(firmware.lockbits);
        for (uint32_t i = 0; firmware.symbol && i < firmware.symbolcount; ++i) std::free(firmware.symbol[i]);
        std::free(firmware.symbol);
    }
};

}  // namespace

VirtualCrawler::VirtualCrawler() : geometry_(core::cs188Crawler().geometry), surface_(core::carpetSurface()) {}

VirtualCrawler::~VirtualCrawler() {
    if (avr_) avr_terminate(avr_);
}

bool VirtualCrawler::start(const VirtualCrawlerOptions& options, std::string& error) {
    options_ = options;
    surface_ = options.surface;
    noise_.seed(options.noiseSeed);
    geometry_.rows = options.rows;
    geometry_.cols = options.cols;
    ElfImage image;
    elf_firmware_t& firmware = image.firmware;
    if (elf_read_firmware(options.elf.c_str(), &firmware) != 0) {
        error = "cannot read the firmware " + options.elf;
        return false;
    }
    avr_ = avr_make_mcu_by_name("atmega32");
    if (!avr_) {
        error = "simavr has no atmega32 core";
        return false;
    }
    avr_init(avr_);
    avr_->log = LOG_ERROR;
    firmware.frequency = kClock;
    avr_load_firmware(avr_, &firmware);
    avr_->frequency = kClock;
    // simavr's default sleep callback usleep()s through the firmware's idle time; simulated time should jump
    // instead (main.cpp throttles to the wall clock itself).
    avr_->sleep = [](avr_t*, avr_cycle_count_t) {};

    // Keep the UART fast (no sleeping while the firmware polls: about 17 times faster) and its bytes off stdout.
    uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(AVR_UART_FLAG_POLL_SLEEP | AVR_UART_FLAG_STDIO);
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    uartInput_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), onUartOutput, this);

    // Pin map (docs/hardware.md): encoder A on INT0 = PD2, direction (encoder B) on PD3, DIP switches on
    // PA0-PA2 closed to ground (on = low), the firmware's measurement pin PB0.
    encoderPin_ = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('D'), IOPORT_IRQ_PIN2);
    directionPin_ = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('D'), IOPORT_IRQ_PIN3);
    // The firmware turns on the pull-ups of these inputs; simavr then reads the port's "external" levels
    // (what the wiring drives), not the pull-ups, where they are set.
    const uint8_t dip =
        static_cast<uint8_t>((options.invert ? 0 : 1) | (options.autostart ? 0 : 2) | (options.resetLearning ? 0 : 4));
    avr_ioport_external_t switches = {'A', 0x07, dip};
    avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL('A'), &switches);
    avr_ioport_external_t encoder = {'D', (1 << 2) | (1 << 3), 1 << 3};
    avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL('D'), &encoder);
    // simavr polls a low INT0/INT1 pin for the "low level" mode, the reset value of ISC, and keeps polling after
    // the firmware selects the rising edge: an endless interrupt storm. Plain edges are all the robot uses.
    avr_extint_set_strict_lvl_trig(avr_, 0, 0);
    avr_extint_set_strict_lvl_trig(avr_, 1, 0);
    avr_raise_irq(directionPin_, 1);
    for (int i = 0; i < 3; ++i)
        avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('A'), IOPORT_IRQ_PIN0 + i), (dip >> i) & 1);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN0), onMarkPin, this);

    avr_cycle_timer_register(avr_, kModelPeriod, onModelTick, this);
    return true;
}

bool VirtualCrawler::run(double seconds) {
    const uint64_t end = avr_->cycle + static_cast<uint64_t>(seconds * kClock);
    while (avr_->cycle < end) {
        const int state = avr_run(avr_);
        if (state == cpu_Done || state == cpu_Crashed) return false;
    }
    return true;
}

double VirtualCrawler::seconds() const {
    return static_cast<double>(avr_->cycle) / kClock;
}
uint64_t VirtualCrawler::cycles() const {
    return avr_->cycle;
}

bool VirtualCrawler::noisy(uint8_t& byte) {
    std::uniform_real_distribution<double> u(0, 1);
    if (options_.dropRate > 0 && u(noise_) < options_.dropRate) return false;
    if (options_.corruptRate > 0 && u(noise_) < options_.corruptRate)
        byte ^= static_cast<uint8_t>(1 + std::uniform_int_distribution<int>(0, 254)(noise_));
    return true;
}

void VirtualCrawler::send(const uint8_t* data, size_t length) {
    for (size_t i = 0; i < length; ++i) {
        uint8_t byte = data[i];
        if (noisy(byte)) toRobot_.push_back(byte);
    }
    if (!uartScheduled_ && !toRobot_.empty()) {
        uartScheduled_ = true;
        avr_cycle_timer_register(avr_, 1, onUartByte, this);
    }
}

std::vector<uint8_t> VirtualCrawler::receive() {
    std::vector<uint8_t> out;
    out.swap(fromRobot_);
    return out;
}

uint64_t VirtualCrawler::onUartByte(avr_t*, uint64_t when, void* param) {
    auto* self = static_cast<VirtualCrawler*>(param);
    if (self->toRobot_.empty()) {
        self->uartScheduled_ = false;
        return 0;
    }
    avr_raise_irq(self->uartInput_, self->toRobot_.front());
    self->toRobot_.pop_front();
    return when + kUartByteCycles;
}

void VirtualCrawler::onUartOutput(avr_irq_t*, uint32_t value, void* param) {
    auto* self = static_cast<VirtualCrawler*>(param);
    uint8_t byte = static_cast<uint8_t>(value);
    if (self->noisy(byte)) self->fromRobot_.push_back(byte);
}

void VirtualCrawler::onMarkPin(avr_irq_t*, uint32_t value, void* param) {
    auto* self = static_cast<VirtualCrawler*>(param);
    const bool high = value != 0;
    if (high == self->markHigh_) return;
    self->markHigh_ = high;
    if (high) {
        self->markStart_ = self->avr_->cycle;
        return;
    }
    const uint64_t cycles = self->avr_->cycle - self->markStart_;
    MarkStats& m = self->marks_;
    m.min = m.count == 0 || cycles < m.min ? cycles : m.min;
    m.max = cycles > m.max ? cycles : m.max;
    m.total += cycles;
    ++m.count;
}

double VirtualCrawler::readPulseUs(int channel) const {
    const uint8_t tccr1a = avr_->data[kTccr1a];
    const double prescaler = kPrescaler[avr_->data[kTccr1b] & 7];
    if (prescaler == 0 || !(tccr1a & (channel == 0 ? kCom1a1 : kCom1b1))) return 0;  // no pulses: servo holds
    const uint16_t at = channel == 0 ? kOcr1aL : kOcr1bL;
    const uint16_t ocr = static_cast<uint16_t>(avr_->data[at] | (avr_->data[at + 1] << 8));
    return ocr * prescaler * 1e6 / kClock;
}

uint64_t VirtualCrawler::onModelTick(avr_t*, uint64_t when, void* param) {
    auto* self = static_cast<VirtualCrawler*>(param);
    self->updateModel();
    const int64_t target = static_cast<int64_t>(std::floor(self->bodyX_ * self->options_.countsPerUnit));
    if (!self->encoderScheduled_ && target != self->emitted_) {
        self->encoderScheduled_ = true;
        avr_cycle_timer_register(self->avr_, kEncoderHalfPeriod, onEncoderEdge, self);
    }
    return when + kModelPeriod;
}

void VirtualCrawler::updateModel() {
    // Servo speed model: each joint slews towards its commanded pulse width at a constant rate.
    const double arm = readPulseUs(0), hand = readPulseUs(1);
    if (arm > 0) armTarget_ = arm;
    if (hand > 0) handTarget_ = hand;
    const double step = options_.servoSpeed * kModelPeriod / kClock;
    auto slew = [step](double& at, double target) {
        at += std::fabs(target - at) <= step ? target - at : (target > at ? step : -step);
    };
    // Pulse width to joint angle: 1.0 ms is the first bucket's angle, 2.0 ms the last one's
    // (docs/hardware.md, "Servo mapping"); between them the joint is anywhere, not just on the grid.
    auto angles = [this](double armUs, double handUs) {
        const double a = std::fmin(1, std::fmax(0, (armUs - 1000) / 1000));
        const double h = std::fmin(1, std::fmax(0, (handUs - 1000) / 1000));
        return core::JointAngles{
            static_cast<core::Value>(geometry_.armMin + a * (geometry_.armMax - geometry_.armMin)),
            static_cast<core::Value>(geometry_.handMin + h * (geometry_.handMax - geometry_.handMin))};
    };
    const core::JointAngles before = angles(armUs_, handUs_);
    slew(armUs_, armTarget_);
    slew(handUs_, handTarget_);
    const core::JointAngles after = angles(armUs_, handUs_);
    if (before.arm != after.arm || before.hand != after.hand)
        bodyX_ += core::subMoveDisplacement(geometry_, surface_, before, after);
}

uint64_t VirtualCrawler::onEncoderEdge(avr_t*, uint64_t when, void* param) {
    // One encoder count per full pulse on INT0; the direction level is set before the rising edge.
    auto* self = static_cast<VirtualCrawler*>(param);
    if (self->encoderHigh_) {
        avr_raise_irq(self->encoderPin_, 0);
        self->encoderHigh_ = false;
        return when + kEncoderHalfPeriod;
    }
    const int64_t target = static_cast<int64_t>(std::floor(self->bodyX_ * self->options_.countsPerUnit));
    if (target != self->emitted_) {
        const bool forward = target > self->emitted_;
        avr_raise_irq(self->directionPin_, forward ? 1 : 0);
        avr_raise_irq(self->encoderPin_, 1);
        self->encoderHigh_ = true;
        self->emitted_ += forward ? 1 : -1;
        return when + kEncoderHalfPeriod;
    }
    self->encoderScheduled_ = false;  // caught up: the model tick restarts the pulses when the body moves
    return 0;
}

}  // namespace firmware
}  // namespace crawlerlab
