// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A simulated Dynamixel AX-12 on a Protocol 1.0 bus, for the virtual lab
// crawler and the firmware's host tests. From the ROBOTIS e-Manual ("AX-12+,
// AX-12A", "Protocol 1.0"): the control table with its factory values and
// ranges, PING, READ, WRITE, REG_WRITE, ACTION, SYNC_WRITE and FACTORY_RESET,
// the Status Return Level, the Return Delay Time, the error bits and the alarm
// shutdown (Torque Limit to 0). Its motion: 0..1023 over 0..300 degrees, the
// no-load speed (59 rpm at 12 V, in proportion to the supply), a drive that
// falls off inside the compliance slope, and a holding torque (the paper's
// 1.17 N m) that a load larger than it stalls: the servo stops, and after
// kOverloadSeconds reports the overload error. Time is in microseconds of the
// bus, so the caller decides the clock (simavr cycles, or a test's ticks).
#include <cstdint>
#include <deque>
#include <vector>

#include "core/dynamixel/ax12_control_table.h"
#include "core/dynamixel/dynamixel_parser.h"

namespace crawlerlab {
namespace firmware {

struct Ax12Physics {
    double supplyVolts = 11.1;          ///< the e-Manual's recommended supply
    double holdingTorqueNm = 1.17;      ///< at Torque Limit 1023 (paper: "maximum holding torque about 1.17 Nm")
    double noLoadRpmAt12V = 59;         ///< e-Manual, "Specifications"
    double stallCurrentAmps = 1.5;      ///< at the stall torque (e-Manual: 1.5 N m at 12 V, 1.5 A)
    double supplyResistanceOhms = 0.2;  ///< battery and cable: the voltage the servos report sags under load
    double ambientCelsius = 25;
    double heatingCelsiusAtFullLoad = 60;  ///< the temperature rise at a continuous full load
    double thermalSeconds = 300;           ///< the motor's thermal time constant
};

class Ax12Servo {
public:
    static constexpr double kOverloadSeconds = 0.1;  ///< how long a load beyond the torque is held before the error
    static constexpr double kByteMicroseconds = 10;  ///< 8N1 at 1 Mbps

    explicit Ax12Servo(uint8_t id, const Ax12Physics& physics = Ax12Physics());
    // The parser points into the servo's own window.
    Ax12Servo(const Ax12Servo&) = delete;
    Ax12Servo& operator=(const Ax12Servo&) = delete;

    /** One byte off the bus, its stop bit ending at `us`. Bytes are ignored while the servo has no power. */
    void receive(uint8_t byte, double us);
    /** The next byte of an answer if its time (start bit) has come by `us`: its value and start time. */
    bool nextByte(double us, uint8_t& byte, double& at);
    bool answering() const { return !answer_.empty(); }

    /**
     * Advances the motion by `seconds`. `loadNm` is the external torque on the horn in the direction of rising
     * positions (the crawler's body and links); `resistNm` an extra torque against any motion (a hand holding
     * the arm); `otherAmps` the current the other servos draw from the same supply.
     */
    void update(double seconds, double loadNm, double resistNm, double otherAmps);

    /** Unplugged (no power, no answers), and plugged in again: power-on with the EEPROM area kept. */
    void setPowered(bool powered);
    bool powered() const { return powered_; }

    uint8_t id() const { return table_[core::ax12::Id]; }
    double position() const { return position_; }  ///< 0..1023
    double current() const { return current_; }    ///< amps, for the shared supply
    uint8_t byte(uint8_t address) const { return table_[address]; }
    uint16_t word(uint8_t address) const;
    /** Packets this servo executed (or answered with an error), for the tests. */
    uint32_t packets() const { return packets_; }

private:
    void factoryDefaults(uint8_t id);
    void powerOn();
    void execute(const core::dynamixel::Packet& packet, double us);
    /** Writes `count` bytes at `address` if every field they touch stays in range; the error bits otherwise. */
    uint8_t write(uint8_t address, const uint8_t* data, uint8_t count);
    void answer(uint8_t error, const uint8_t* parameters, uint8_t count, double us);
    uint8_t statusErrors() const;
    void setWord(uint8_t address, uint16_t value);
    void updateMoving();

    Ax12Physics physics_;
    uint8_t table_[core::ax12::kControlTableSize];
    uint8_t window_[core::dynamixel::parserWindowFor(core::dynamixel::kMaxParameters)];
    core::dynamixel::PacketParser parser_;
    double lastByteUs_ = -1e9;
    std::deque<uint8_t> answer_;
    double answerAt_ = 0;              ///< the start time of the answer's next byte
    std::vector<uint8_t> registered_;  ///< a REG_WRITE's address and data, until ACTION
    bool powered_ = true;
    bool overload_ = false;       ///< latched until Torque Limit is written again
    double overloadSeconds_ = 0;  ///< how long the load has been beyond the torque
    double position_ = 512;
    double speed_ = 0;  ///< position units per second, signed
    double temperature_;
    double current_ = 0;
    double volts_;
    uint32_t packets_ = 0;
};

}  // namespace firmware
}  // namespace crawlerlab
