// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/virtual_crawler.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/protocol/frame_decoder.h"
#include "core/protocol/messages.h"
#include "firmware/app/lab_joint_map.h"
#include "firmware/sim/lab_servo_bus.h"

extern "C" {
#include <avr_eeprom.h>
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
const uint64_t kModelPeriod = kClock / 4000;  // 250 us: a servo moves 0.6 us of pulse width per tick
const uint64_t kEncoderHalfPeriod = kClock / 40000;  // 25 us high, 25 us low: up to 20 000 counts/s
const uint64_t kUartByteCycles = kClock / 1920;  // 10 bits (8N1) at 19200 baud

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

const char* mcuName(VirtualRobot robot) { return robot == VirtualRobot::Lab ? "atmega644p" : "atmega32"; }

VirtualCrawler::VirtualCrawler() : geometry_(core::cs188Crawler().geometry), surface_(core::carpetSurface()) {}

VirtualCrawler::~VirtualCrawler() {
    if (avr_) avr_terminate(avr_);
}

bool VirtualCrawler::start(const VirtualCrawlerOptions& options, std::string& error) {
    options_ = options;
    noise_.seed(options.noiseSeed);
    slipNoise_.seed(options.noiseSeed ^ 0x5117u);  // its own stream: the radio's noise does not shift the slip
    surface_ = core::defaultSurface(options.surface);
    geometry_ = core::robotCrawler(options.rows, options.cols, surface_).geometry;
    ElfImage image;
    elf_firmware_t& firmware = image.firmware;
    const bool lab = options.robot == VirtualRobot::Lab;
    const char* mcu = mcuName(options.robot);
    if (!options.flash.empty()) {
        // A programmed chip: its flash up to the last programmed byte, its EEPROM as it is (ElfImage frees both).
        size_t used = options.flash.size();
        while (used > 0 && options.flash[used - 1] == 0xFF) --used;
        firmware.flashsize = static_cast<uint32_t>(used);
        firmware.flash = static_cast<uint8_t*>(std::malloc(std::max<size_t>(used, 1)));
        std::memcpy(firmware.flash, options.flash.data(), used);
        firmware.eesize = static_cast<uint32_t>(options.eeprom.size());
        firmware.eeprom = static_cast<uint8_t*>(std::malloc(std::max<size_t>(options.eeprom.size(), 1)));
        std::memcpy(firmware.eeprom, options.eeprom.data(), options.eeprom.size());
    } else if (elf_read_firmware(options.elf.c_str(), &firmware) != 0) {
        error = "cannot read the firmware " + options.elf;
        return false;
    }
    // The other robot's image would run on the wrong pins and registers and do nothing. The linker drops the
    // .mmcu section, but the vector table tells the MCUs apart: the ATmega32 has 21 vectors, the 644P 31.
    bool has644Vectors = false;
    for (uint32_t i = 0; firmware.symbol && i < firmware.symbolcount; ++i)
        has644Vectors |= std::strcmp(firmware.symbol[i]->symbol, "__vector_30") == 0;
    if (firmware.symbol && has644Vectors != lab) {
        error = options.elf + " is an image for the " + (lab ? "atmega32" : "atmega644p") + ", not for the " +
                (lab ? "lab robot's " : "prototype's ") + mcu;
        return false;
    }
    avr_ = avr_make_mcu_by_name(mcu);
    if (!avr_) {
        error = std::string("simavr has no ") + mcu + " core";
        return false;
    }
    avr_init(avr_);
    avr_->log = LOG_ERROR;
    firmware.frequency = kClock;
    avr_load_firmware(avr_, &firmware);
    avr_->frequency = kClock;
    flashBytes_ = firmware.flashsize;
    paintStack(firmware);
    symbols_.clear();
    for (uint32_t i = 0; firmware.symbol && i < firmware.symbolcount; ++i)
        symbols_.emplace_back(firmware.symbol[i]->symbol, firmware.symbol[i]->addr);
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
    // simavr hands the firmware one byte of its receive FIFO per byte time of its own UART model, which can fall
    // behind this bridge's line rate, and drops whatever arrives while the FIFO is full: on the lab image a long
    // burst overran it and lost the frame after it. So the bridge also obeys the UART's flow control (XOFF when
    // the FIFO is full, XON when it has room), as a host with RTS/CTS would.
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), onUartXoff, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), onUartXon, this);

    // Pin map (docs/hardware.md): encoder A on INT0 = PD2, direction (encoder B) on PD3 (the lab board: A on PB2,
    // B on PB1, since USART1 has PD2/PD3), DIP switches on PA0-PA2 closed to ground (on = low), the firmware's
    // measurement pin PB0.
    const char encoderPort = lab ? 'B' : 'D';
    const int encoderA = 2, encoderB = lab ? 1 : 3;  // PB2 / PD2
    encoderPin_ = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(encoderPort), IOPORT_IRQ_PIN0 + encoderA);
    directionPin_ = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(encoderPort), IOPORT_IRQ_PIN0 + encoderB);
    // The firmware turns on the pull-ups of these inputs; simavr then reads the port's "external" levels
    // (what the wiring drives), not the pull-ups, where they are set.
    const uint8_t dip = static_cast<uint8_t>((options.invert ? 0 : 1) | (options.autostart ? 0 : 2) |
                                             (options.resetLearning ? 0 : 4));
    avr_ioport_external_t switches = {'A', 0x07, dip};
    avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL('A'), &switches);
    avr_ioport_external_t encoder = {static_cast<unsigned long>(encoderPort),
                                     static_cast<unsigned long>((1 << encoderA) | (1 << encoderB)),
                                     static_cast<unsigned long>(1 << encoderB)};
    avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL(encoderPort), &encoder);
    // simavr polls a low INT0/INT1 pin for the "low level" mode, the reset value of ISC, and keeps polling after
    // the firmware selects the rising edge: an endless interrupt storm. Plain edges are all the robot uses.
    avr_extint_set_strict_lvl_trig(avr_, 0, 0);
    avr_extint_set_strict_lvl_trig(avr_, 1, 0);
    avr_raise_irq(directionPin_, 1);
    for (int i = 0; i < 3; ++i)
        avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('A'), IOPORT_IRQ_PIN0 + i), (dip >> i) & 1);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN0), onMarkPin, this);
    if (lab) bus_.reset(new LabServoBus(avr_, kClock, options.servos));

    avr_cycle_timer_register(avr_, kModelPeriod, onModelTick, this);
    // As a host would: SetSeed, SetAlgorithm and SetExploration before the first move (the firmware waits for the
    // servos at power-up, 150 ms); the ACKs stay here, so that a host connecting later sees only its own answers.
    if (options.robotSeed >= 0 &&
        !command(core::protocol::makeSetSeed(0, static_cast<uint32_t>(options.robotSeed)), "SetSeed", error))
        return false;
    if (options.robotAlgorithm >= 0 &&
        !command(core::protocol::makeSetAlgorithm(2, static_cast<core::protocol::Algorithm>(options.robotAlgorithm)),
                 "SetAlgorithm", error))
        return false;
    if (options.robotExploration >= 0 &&
        !command(
            core::protocol::makeSetExploration(1, static_cast<core::protocol::Exploration>(options.robotExploration)),
            "SetExploration", error))
        return false;
    return true;
}

bool VirtualCrawler::command(const core::protocol::Message& m, const char* name, std::string& error) {
    // Not before the firmware has enabled its receiver (bytes sent at cycle 1 would be lost).
    uint8_t frame[core::protocol::kMaxWireSize];
    const size_t n = core::protocol::encodeMessage(m, frame, sizeof frame);
    const bool ran = run(0.01);
    if (ran) send(frame, n);
    if (!ran || !run(0.02)) {
        error = std::string("the firmware stopped during ") + name;
        return false;
    }
    const std::vector<uint8_t> reply = receive();
    if (options_.dropRate > 0 || options_.corruptRate > 0) return true;  // the noisy line may eat either way
    uint8_t body[core::protocol::kMaxBodySize];
    core::protocol::FrameDecoder decoder(body, sizeof body);
    core::protocol::Message answer;
    bool acknowledged = false;
    for (uint8_t b : reply)
        if (decoder.push(b) && core::protocol::parseMessage(decoder.frame(), answer) == core::protocol::Status::Ok)
            acknowledged = acknowledged || (answer.type == m.type && !answer.isNak());
    if (!acknowledged) error = std::string("the firmware did not acknowledge ") + name;
    return acknowledged;
}

int32_t VirtualCrawler::symbol(const std::string& name) const {
    // avr-gcc places data space at 0x800000 in the ELF; simavr's data[] starts at 0.
    for (const auto& s : symbols_)
        if (s.first == name) return static_cast<int32_t>(s.second & 0xFFFF);
    return -1;
}

uint8_t VirtualCrawler::ram(uint32_t address) const {
    return address <= avr_->ramend ? avr_->data[address] : 0;
}

int VirtualCrawler::stackSpace() const {
    return stackFloor_ == 0 ? -1 : static_cast<int>(avr_->ramend) - stackFloor_ + 1;
}

void VirtualCrawler::paintStack(const elf_firmware_t& firmware) {
    // Everything between the end of .bss and RAMEND is the stack's (the firmware allocates nothing): paint it
    // before the first instruction, and the deepest byte the stack has overwritten shows its high-water mark.
    for (uint32_t i = 0; firmware.symbol && i < firmware.symbolcount; ++i)
        if (std::strcmp(firmware.symbol[i]->symbol, "__bss_end") == 0) stackFloor_ = firmware.symbol[i]->addr & 0xFFFF;
    for (uint32_t a = stackFloor_; stackFloor_ != 0 && a <= avr_->ramend; ++a) avr_->data[a] = kStackPaint;
}

bool VirtualCrawler::blankChip(VirtualRobot robot, ProgrammableChip& chip, std::string& error) {
    avr_t* avr = avr_make_mcu_by_name(mcuName(robot));
    if (!avr) {
        error = std::string("simavr has no ") + mcuName(robot) + " core";
        return false;
    }
    avr_init(avr);
    chip.flash.assign(avr->flashend + 1, 0xFF);
    chip.eeprom.assign(avr->e2end + 1, 0xFF);
    std::copy(avr->signature, avr->signature + 3, chip.signature);
    chip.lowFuse = avr->fuse[0];
    chip.highFuse = avr->fuse[1];
    chip.extendedFuse = avr->fuse[2];
    chip.lockBits = 0xFF;
    avr_terminate(avr);
    return true;
}

void VirtualCrawler::copyMemories(ProgrammableChip& chip) const {
    chip.flash.assign(avr_->flash, avr_->flash + avr_->flashend + 1);
    // The EEPROM is a peripheral in simavr: read it through its ioctl.
    std::vector<uint8_t> eeprom(avr_->e2end + 1, 0xFF);
    avr_eeprom_desc_t all = {eeprom.data(), 0, static_cast<uint32_t>(eeprom.size())};
    if (avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &all) == 0) chip.eeprom = eeprom;
}

int VirtualCrawler::stackHeadroom() const {
    if (stackFloor_ == 0) return -1;
    int free = 0;
    while (stackFloor_ + free <= avr_->ramend && avr_->data[stackFloor_ + free] == kStackPaint) ++free;
    return free;
}

bool VirtualCrawler::run(double seconds) {
    const uint64_t end = avr_->cycle + static_cast<uint64_t>(seconds * kClock);
    while (avr_->cycle < end) {
        const int state = avr_run(avr_);
        if (state == cpu_Done || state == cpu_Crashed) return false;
    }
    return true;
}

double VirtualCrawler::seconds() const { return static_cast<double>(avr_->cycle) / kClock; }
uint64_t VirtualCrawler::cycles() const { return avr_->cycle; }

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
    if (self->toRobot_.empty() || self->uartFull_) {
        self->uartScheduled_ = false;  // onUartXon resumes
        return 0;
    }
    avr_raise_irq(self->uartInput_, self->toRobot_.front());
    self->toRobot_.pop_front();
    return when + kUartByteCycles;
}

void VirtualCrawler::onUartXoff(avr_irq_t*, uint32_t, void* param) {
    static_cast<VirtualCrawler*>(param)->uartFull_ = true;
}

void VirtualCrawler::onUartXon(avr_irq_t*, uint32_t, void* param) {
    auto* self = static_cast<VirtualCrawler*>(param);
    self->uartFull_ = false;
    if (!self->uartScheduled_ && !self->toRobot_.empty()) {
        self->uartScheduled_ = true;
        avr_cycle_timer_register(self->avr_, kUartByteCycles, onUartByte, self);
    }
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
    const int64_t target = static_cast<int64_t>(std::floor(self->wheelX_ * self->options_.countsPerUnit));
    if (!self->encoderScheduled_ && target != self->emitted_) {
        self->encoderScheduled_ = true;
        avr_cycle_timer_register(self->avr_, kEncoderHalfPeriod, onEncoderEdge, self);
    }
    return when + kModelPeriod;
}

void VirtualCrawler::jointFractions(double& arm, double& hand) {
    if (bus_) {
        // AX-12 positions to joint angles: the lab firmware's first and last cell positions are the joint ranges'
        // ends (firmware/app/lab_joint_map.h).
        arm = (bus_->servo(0).position() - kArmPositionMin) / (kArmPositionMax - kArmPositionMin);
        hand = (bus_->servo(1).position() - kHandPositionMin) / (kHandPositionMax - kHandPositionMin);
    } else {
        // Pulse width to joint angle: 1.0 ms is the first bucket's angle, 2.0 ms the last one's
        // (docs/hardware.md, "Servo mapping").
        arm = (armUs_ - 1000) / 1000;
        hand = (handUs_ - 1000) / 1000;
    }
    arm = std::fmin(1, std::fmax(0, arm));
    hand = std::fmin(1, std::fmax(0, hand));
}

void VirtualCrawler::newMove() {
    // The prototype's passive wheel slips anew on every stroke; the lab crawler's belt does not slip.
    std::normal_distribution<double> gauss(0, 1);
    slipFactor_ = bus_ ? 1 : std::fmax(0, 1 + options_.slip * gauss(slipNoise_));
    if (moveStart_) moveStart_();
}

void VirtualCrawler::updateModel() {
    // Between grid cells the joints are anywhere, not just on the grid.
    auto angles = [this]() {
        double a, h;
        jointFractions(a, h);
        return core::JointAngles{static_cast<core::Value>(geometry_.armMin + a * (geometry_.armMax - geometry_.armMin)),
                                 static_cast<core::Value>(geometry_.handMin + h * (geometry_.handMax - geometry_.handMin))};
    };
    const core::JointAngles before = angles();
    const double seconds = static_cast<double>(kModelPeriod) / kClock;
    if (bus_) {
        // The AX-12s move under what the crawler's kinematics load them with; the joint angle's direction is the
        // servo position's (both grow together). The loads per radian are torques on the horn.
        loads_ = labCrawlerLoads(geometry_, surface_, options_.masses, before,
                                 lastDisplacement_ > 0 ? 1 : lastDisplacement_ < 0 ? -1 : 0);
        const double loads[LabServoBus::kServos] = {loads_.armNm, loads_.handNm};
        bus_->update(seconds, loads);
        const uint32_t goals = static_cast<uint32_t>(bus_->servo(0).word(core::ax12::GoalPosition)) << 16 |
                               bus_->servo(1).word(core::ax12::GoalPosition);
        if (goals != labGoals_) newMove();
        labGoals_ = goals;
    } else {
        // Servo speed model: each joint slews towards its commanded pulse width at a constant rate.
        const double arm = readPulseUs(0), hand = readPulseUs(1);
        if ((arm > 0 && arm != armTarget_) || (hand > 0 && hand != handTarget_)) newMove();
        if (arm > 0) armTarget_ = arm;
        if (hand > 0) handTarget_ = hand;
        const double step = options_.servoSpeed * seconds;
        auto slew = [step](double& at, double target) {
            at += std::fabs(target - at) <= step ? target - at : (target > at ? step : -step);
        };
        slew(armUs_, armTarget_);
        slew(handUs_, handTarget_);
    }
    const core::JointAngles after = angles();
    lastDisplacement_ = 0;
    if (before.arm != after.arm || before.hand != after.hand)
        lastDisplacement_ = core::subMoveDisplacement(geometry_, surface_, before, after);
    bodyX_ += lastDisplacement_;
    wheelX_ += lastDisplacement_ * slipFactor_;
}

uint64_t VirtualCrawler::onEncoderEdge(avr_t*, uint64_t when, void* param) {
    // One encoder count per full pulse on INT0; the direction level is set before the rising edge.
    auto* self = static_cast<VirtualCrawler*>(param);
    if (self->encoderHigh_) {
        avr_raise_irq(self->encoderPin_, 0);
        self->encoderHigh_ = false;
        return when + kEncoderHalfPeriod;
    }
    const int64_t target = static_cast<int64_t>(std::floor(self->wheelX_ * self->options_.countsPerUnit));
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
