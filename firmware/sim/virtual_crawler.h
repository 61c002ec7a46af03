// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The virtual crawler: the real firmware ELF runs in simavr (an ATmega32 at
// 16 MHz) and sees what the robot would see. Servo pulse widths are read from
// Timer1, the joints follow them at a servo's speed, core's kinematic crawler
// turns the joint motion into body motion, and the body's travel comes back
// as encoder pulses on INT0 with a direction level on PD3. The UART is a byte
// queue in each direction with optional radio noise; main.cpp bridges it to a
// pseudo-terminal, tests drive it directly.
//
// The laboratory crawler (VirtualRobot::Lab) runs the lab image on an
// ATmega644P: its joints are two simulated AX-12s on USART1 (lab_servo_bus.h)
// that carry the load of the crawler's kinematics (lab_crawler_load.h), and
// its belt encoder pulses PB2 (a pin-change interrupt) with the direction on
// PB1.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/crawler_kinematics.h"
#include "core/protocol/messages.h"
#include "firmware/sim/ax12_servo.h"
#include "firmware/sim/lab_crawler_load.h"
#include "firmware/sim/stk500_programmer.h"

struct avr_t;
struct avr_irq_t;
struct elf_firmware_t;

namespace crawlerlab {
namespace firmware {

class LabServoBus;

enum class VirtualRobot { Prototype, Lab };

struct VirtualCrawlerOptions {
    VirtualRobot robot = VirtualRobot::Prototype;
    std::string elf;
    bool invert = false;         ///< DIP switch 1: the encoder counts backwards
    bool autostart = false;      ///< DIP switch 2: walk at power-up
    bool resetLearning = false;  ///< DIP switch 3: ignore the EEPROM's tables
    double dropRate = 0;         ///< probability that a byte is lost, each direction
    double corruptRate = 0;      ///< probability that a byte arrives with random bits flipped
    uint32_t noiseSeed = 1;
    int rows = 5, cols = 5;        ///< the firmware's grid (the pulse-to-angle mapping uses the full servo travel)
    double countsPerUnit = 1;      ///< encoder counts per unit of body travel (CS188 units)
    double servoSpeed = 2222;      ///< servo slew in microseconds of pulse width per second (60 degrees in 0.15 s)
    core::SurfaceKind surface = core::SurfaceKind::Carpet;  ///< with the defaults of core/crawler_surface.h
    /**
     * The wheel's slip: every move the encoder counts its travel times 1 + slip * N(0, 1), drawn per move
     * (docs/hardware.md, "Encoder noise", says where 0.1 comes from); 0 counts the body's travel exactly. On top
     * of it the count is always whole ticks, so a move's count is off by up to one tick.
     */
    double slip = 0.1;
    int64_t robotSeed = -1;  ///< >= 0: sent to the robot as SetSeed at power-up (its ACK is not passed on)
    /** >= 0: sent to the robot as SetAlgorithm (protocol::Algorithm) at power-up, after the seed. */
    int robotAlgorithm = -1;
    /** >= 0: sent to the robot as SetExploration (protocol::Exploration) at power-up, after the algorithm. */
    int robotExploration = -1;
    LabCrawlerMasses masses;       ///< the lab crawler's masses, for its servos' loads
    Ax12Physics servos;            ///< the lab crawler's AX-12s
    /**
     * A programmed chip's memories (a programmer wrote them, stk500_programmer.h), run instead of the ELF when
     * `flash` is not empty: the MCU starts them from its reset vector.
     */
    std::vector<uint8_t> flash, eeprom;
};

/** Cycle counts of the sections the firmware marks on PB0 (hal_mark: the value-iteration sweep). */
struct MarkStats {
    uint64_t count = 0, total = 0, min = 0, max = 0;
};

class VirtualCrawler {
public:
    VirtualCrawler();
    ~VirtualCrawler();
    VirtualCrawler(const VirtualCrawler&) = delete;
    VirtualCrawler& operator=(const VirtualCrawler&) = delete;

    /** Loads the ELF (or the programmed flash) and powers the robot on; false with a message in `error`. */
    bool start(const VirtualCrawlerOptions& options, std::string& error);

    /**
     * The chip of `robot`, erased, as it comes from the factory: its signature, default fuses and memory sizes
     * from simavr's core of that MCU. False with a message when simavr has no such core.
     */
    static bool blankChip(VirtualRobot robot, ProgrammableChip& chip, std::string& error);
    /** The running MCU's flash and EEPROM into `chip` (which blankChip() made for this robot). */
    void copyMemories(ProgrammableChip& chip) const;

    /** Runs the simulation for `seconds` of simulated time; false if the firmware crashed or stopped. */
    bool run(double seconds);

    double seconds() const;
    uint64_t cycles() const;

    /** Queues bytes to the robot's RX pin, sent at 19200 baud (10 bits per byte), noise applied. */
    void send(const uint8_t* data, size_t length);
    void send(const std::vector<uint8_t>& data) { send(data.data(), data.size()); }
    /** Everything the robot transmitted since the last call (noise applied). */
    std::vector<uint8_t> receive();
    bool sendQueueEmpty() const { return toRobot_.empty(); }
    /** Changes the line's noise from now on (a soak reads the true tables over a clean line between noisy ones). */
    void setNoise(double dropRate, double corruptRate) {
        options_.dropRate = dropRate;
        options_.corruptRate = corruptRate;
    }

    double bodyX() const { return bodyX_; }
    /** What the wheel rolled (and the encoder counts): the body's travel with the slip. */
    double wheelX() const { return wheelX_; }
    /** The lab crawler's servo bus; null for the prototype. */
    LabServoBus* servoBus() { return bus_.get(); }
    /** The loads on the lab crawler's joints at the last model tick. */
    const JointLoads& loads() const { return loads_; }
    int64_t encoderTicks() const { return emitted_; }
    double armPulseUs() const { return armTarget_; }
    double handPulseUs() const { return handTarget_; }
    const MarkStats& marks() const { return marks_; }
    /**
     * Bytes of SRAM between the end of .bss and the deepest the stack has reached so far (its high-water mark,
     * from the SRAM painted at power-on); -1 when the ELF has no __bss_end symbol.
     */
    int stackHeadroom() const;
    /** The image's flash bytes (.text and .data), as simavr loaded them. */
    uint32_t flashBytes() const { return flashBytes_; }
    void resetMarks() { marks_ = MarkStats(); }

    /** The data-space address of a firmware symbol (from the ELF), or -1. */
    int32_t symbol(const std::string& name) const;
    /** A byte and little-endian words of the simulated SRAM (data-space addresses). */
    uint8_t ram(uint32_t address) const;
    uint16_t ram16(uint32_t address) const { return static_cast<uint16_t>(ram(address) | ram(address + 1) << 8); }
    uint32_t ram32(uint32_t address) const { return ram16(address) | static_cast<uint32_t>(ram16(address + 2)) << 16; }

    /** Bytes between the end of .bss and the top of RAM: the most the stack could have; -1 as stackHeadroom(). */
    int stackSpace() const;

private:
    /** One command at power-up, its answer checked (an ACK of the same type). */
    bool command(const core::protocol::Message& m, const char* name, std::string& error);

public:
    /** Called whenever the servos are commanded to a new cell: a move begins, the one before it was learned. */
    void onMoveStart(std::function<void()> callback) { moveStart_ = std::move(callback); }

private:
    static uint64_t onModelTick(avr_t* avr, uint64_t when, void* self);
    static uint64_t onEncoderEdge(avr_t* avr, uint64_t when, void* self);
    static uint64_t onUartByte(avr_t* avr, uint64_t when, void* self);
    static void onUartOutput(avr_irq_t* irq, uint32_t value, void* self);
    static void onUartXoff(avr_irq_t* irq, uint32_t value, void* self);
    static void onUartXon(avr_irq_t* irq, uint32_t value, void* self);
    static void onMarkPin(avr_irq_t* irq, uint32_t value, void* self);

    void updateModel();
    /** The servos were sent to a new cell: the wheel's slip for the move, and the move-start callback. */
    void newMove();
    void paintStack(const elf_firmware_t& firmware);
    /** The joints' positions as fractions of their grid range (0 the first row or column, 1 the last). */
    void jointFractions(double& arm, double& hand);
    double readPulseUs(int channel) const;
    bool noisy(uint8_t& byte);

    VirtualCrawlerOptions options_;
    avr_t* avr_ = nullptr;
    avr_irq_t* uartInput_ = nullptr;
    avr_irq_t* encoderPin_ = nullptr;
    avr_irq_t* directionPin_ = nullptr;
    core::CrawlerGeometry geometry_;
    core::Surface surface_;
    double armUs_ = 1500, handUs_ = 1500, armTarget_ = 1500, handTarget_ = 1500;
    double bodyX_ = 0, wheelX_ = 0;
    double slipFactor_ = 1;
    std::mt19937 slipNoise_;
    std::function<void()> moveStart_;
    std::vector<std::pair<std::string, uint32_t>> symbols_;
    uint32_t labGoals_ = 0;  ///< both AX-12s' goal positions at the last tick: a change starts a move
    double lastDisplacement_ = 0;
    std::unique_ptr<LabServoBus> bus_;
    JointLoads loads_{0, 0, false};
    int64_t emitted_ = 0;
    bool encoderHigh_ = false, encoderScheduled_ = false, uartScheduled_ = false;
    bool uartFull_ = false;  ///< simavr's receive FIFO is full (XOFF): hold the bytes until XON
    std::deque<uint8_t> toRobot_;
    std::vector<uint8_t> fromRobot_;
    std::mt19937 noise_;
    uint64_t markStart_ = 0;
    bool markHigh_ = false;
    MarkStats marks_;
    static const uint8_t kStackPaint = 0xA5;
    uint16_t stackFloor_ = 0;
    uint32_t flashBytes_ = 0;
};

}  // namespace firmware
}  // namespace crawlerlab
