// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/ax12_servo.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab {
namespace firmware {

namespace dxl = core::dynamixel;
namespace ax12 = core::ax12;

namespace {

/** A writable field of the control table and its range (e-Manual, the control table's descriptions). */
struct Field {
    uint8_t address, size;
    uint16_t min, max;
};
const Field kWritable[] = {
    {ax12::Id, 1, 0, 253},
    {ax12::BaudRate, 1, 0, 254},
    {ax12::ReturnDelayTime, 1, 0, 254},
    {ax12::CwAngleLimit, 2, 0, 1023},
    {ax12::CcwAngleLimit, 2, 0, 1023},
    {ax12::TemperatureLimit, 1, 0, 150},
    {ax12::MinVoltageLimit, 1, 50, 250},
    {ax12::MaxVoltageLimit, 1, 50, 250},
    {ax12::MaxTorque, 2, 0, 1023},
    {ax12::StatusReturnLevel, 1, 0, 2},
    {ax12::AlarmLed, 1, 0, 127},
    {ax12::Shutdown, 1, 0, 127},
    {ax12::TorqueEnable, 1, 0, 1},
    {ax12::Led, 1, 0, 1},
    {ax12::CwComplianceMargin, 1, 0, 255},
    {ax12::CcwComplianceMargin, 1, 0, 255},
    {ax12::CwComplianceSlope, 1, 1, 254},
    {ax12::CcwComplianceSlope, 1, 1, 254},
    {ax12::GoalPosition, 2, 0, 1023},
    {ax12::MovingSpeed, 2, 0, 1023},
    {ax12::TorqueLimit, 2, 0, 1023},
    {ax12::Lock, 1, 0, 1},
    {ax12::Punch, 2, 0, 1023},
};

const Field* fieldAt(uint8_t address) {
    for (const Field& f : kWritable)
        if (address >= f.address && address < f.address + f.size) return &f;
    return nullptr;
}

// Position units per second for one rpm: 360 degrees a turn, 1024 units per 300 degrees.
const double kUnitsPerSecondPerRpm = 360.0 / 60.0 * 1024.0 / 300.0;
// Moving Speed and Present Speed count in about 0.111 rpm.
const double kSpeedUnitRpm = 0.111;
// The byte-to-byte time after which a servo waits for a new header (e-Manual, "Byte to Byte Time").
const double kByteGapUs = 100000;

}  // namespace

Ax12Servo::Ax12Servo(uint8_t id, const Ax12Physics& physics)
    : physics_(physics),
      parser_(window_, sizeof window_),
      temperature_(physics.ambientCelsius),
      volts_(physics.supplyVolts) {
    factoryDefaults(id);
    powerOn();
}

void Ax12Servo::factoryDefaults(uint8_t id) {
    // The EEPROM area's factory values (e-Manual, "Control Table of EEPROM Area"); powerOn() sets the RAM area.
    std::fill(table_, table_ + sizeof table_, 0);
    setWord(ax12::ModelNumber, ax12::kModelNumber);
    table_[ax12::FirmwareVersion] = 24;
    table_[ax12::Id] = id;
    table_[ax12::BaudRate] = 1;  // 1 Mbps
    table_[ax12::ReturnDelayTime] = 250;
    setWord(ax12::CwAngleLimit, 0);
    setWord(ax12::CcwAngleLimit, 1023);
    table_[ax12::TemperatureLimit] = 70;
    table_[ax12::MinVoltageLimit] = 60;
    table_[ax12::MaxVoltageLimit] = 140;
    setWord(ax12::MaxTorque, 1023);
    table_[ax12::StatusReturnLevel] = 2;
    table_[ax12::AlarmLed] = 36;
    table_[ax12::Shutdown] = 36;
}

void Ax12Servo::powerOn() {
    // RAM area (e-Manual, "Control Table of RAM Area"): torque off, compliance 1/32, the goal where it stands,
    // Torque Limit from Max Torque.
    for (uint8_t a = ax12::TorqueEnable; a < ax12::kControlTableSize; ++a) table_[a] = 0;
    table_[ax12::CwComplianceMargin] = table_[ax12::CcwComplianceMargin] = 1;
    table_[ax12::CwComplianceSlope] = table_[ax12::CcwComplianceSlope] = 32;
    setWord(ax12::GoalPosition, static_cast<uint16_t>(std::lround(position_)));
    setWord(ax12::TorqueLimit, word(ax12::MaxTorque));
    setWord(ax12::Punch, 32);
    overload_ = false;
    overloadSeconds_ = 0;
    speed_ = current_ = 0;
    registered_.clear();
    parser_.reset();
    update(0, 0, 0, 0);
}

void Ax12Servo::setPowered(bool powered) {
    if (powered && !powered_) {
        powered_ = true;
        powerOn();
    }
    powered_ = powered;
    if (!powered) {
        answer_.clear();
        current_ = 0;
    }
}

uint16_t Ax12Servo::word(uint8_t address) const {
    return dxl::word(table_ + address);
}
void Ax12Servo::setWord(uint8_t address, uint16_t value) {
    dxl::putWord(table_ + address, value);
}

uint8_t Ax12Servo::statusErrors() const {
    uint8_t e = overload_ ? dxl::ErrorOverload : 0;
    if (temperature_ > table_[ax12::TemperatureLimit]) e |= dxl::ErrorOverheating;
    const double tenths = volts_ * 10;
    if (tenths < table_[ax12::MinVoltageLimit] || tenths > table_[ax12::MaxVoltageLimit]) e |= dxl::ErrorInputVoltage;
    return e;
}

void Ax12Servo::receive(uint8_t byte, double us) {
    if (!powered_) return;
    if (us - lastByteUs_ > kByteGapUs) parser_.reset();
    lastByteUs_ = us;
    parser_.push(byte);
    dxl::Packet p;
    dxl::ParseEvent event;
    while ((event = parser_.take(p)) != dxl::ParseEvent::None) {
        if (event == dxl::ParseEvent::Packet) {
            execute(p, us);
        } else if (p.id == id() && table_[ax12::StatusReturnLevel] >= 1) {
            ++packets_;
            answer(statusErrors() | dxl::ErrorChecksum, nullptr, 0, us);  // a damaged packet addressed to it
        }
    }
}

bool Ax12Servo::nextByte(double us, uint8_t& byte, double& at) {
    if (answer_.empty() || answerAt_ > us) return false;
    byte = answer_.front();
    at = answerAt_;
    answer_.pop_front();
    answerAt_ += kByteMicroseconds;
    return true;
}

void Ax12Servo::answer(uint8_t error, const uint8_t* parameters, uint8_t count, double us) {
    uint8_t packet[dxl::kMaxParameters + dxl::kPacketOverhead];
    const size_t n = dxl::writePacket(packet, sizeof packet, id(), error, parameters, count);
    // The answer starts Return Delay Time (2 us units) after the instruction's last byte.
    const double start = us + 2.0 * table_[ax12::ReturnDelayTime];
    if (answer_.empty()) answerAt_ = start;
    answer_.insert(answer_.end(), packet, packet + n);
}

uint8_t Ax12Servo::write(uint8_t address, const uint8_t* data, uint8_t count) {
    if (count == 0 || address + count > ax12::kControlTableSize) return dxl::ErrorRange;
    uint8_t next[ax12::kControlTableSize];
    std::copy(table_, table_ + sizeof table_, next);
    std::copy(data, data + count, next + address);
    for (int a = address; a < address + count; ++a) {
        const Field* f = fieldAt(static_cast<uint8_t>(a));
        if (!f) return dxl::ErrorRange;                                                     // read-only or reserved
        if (f->address < ax12::TorqueEnable && table_[ax12::Lock]) return dxl::ErrorRange;  // EEPROM locked
        const uint16_t value = f->size == 2 ? dxl::word(next + f->address) : next[f->address];
        if (value < f->min || value > f->max) return dxl::ErrorRange;
    }
    const uint16_t goal = dxl::word(next + ax12::GoalPosition);
    const bool goalWritten = address < ax12::GoalPosition + 2 && address + count > ax12::GoalPosition;
    if (goalWritten && (goal < dxl::word(next + ax12::CwAngleLimit) || goal > dxl::word(next + ax12::CcwAngleLimit)))
        return dxl::ErrorAngleLimit;
    const bool torqueLimitWritten = address < ax12::TorqueLimit + 2 && address + count > ax12::TorqueLimit;
    std::copy(next, next + sizeof next, table_);
    if (torqueLimitWritten && word(ax12::TorqueLimit) != 0) {
        overload_ = false;  // the shutdown is undone by a new Torque Limit (e-Manual, "Torque Limit")
        overloadSeconds_ = 0;
    }
    updateMoving();
    return 0;
}

void Ax12Servo::execute(const dxl::Packet& p, double us) {
    const bool broadcast = p.id == dxl::kBroadcastId;
    if (!broadcast && p.id != id()) return;
    ++packets_;
    const uint8_t level = table_[ax12::StatusReturnLevel];
    uint8_t error = 0;
    switch (static_cast<dxl::Instruction>(p.code)) {
    case dxl::Instruction::Ping:
        // Answered whatever the Status Return Level; to the broadcast ID every servo would answer at once and
        // the answers collide, so the model stays silent there.
        if (!broadcast) answer(statusErrors(), nullptr, 0, us);
        return;
    case dxl::Instruction::Read: {
        if (p.count != 2) {
            error = dxl::ErrorInstruction;
        } else if (p.parameters[1] == 0 || p.parameters[0] + p.parameters[1] > ax12::kControlTableSize) {
            error = dxl::ErrorRange;
        } else {
            if (!broadcast && level >= 1) answer(statusErrors(), table_ + p.parameters[0], p.parameters[1], us);
            return;
        }
        if (!broadcast && level >= 1) answer(statusErrors() | error, nullptr, 0, us);
        return;
    }
    case dxl::Instruction::Write:
        error = p.count < 2 ? static_cast<uint8_t>(dxl::ErrorInstruction)
                            : write(p.parameters[0], p.parameters + 1, static_cast<uint8_t>(p.count - 1));
        break;
    case dxl::Instruction::RegWrite:
        if (p.count < 2) {
            error = dxl::ErrorInstruction;
        } else {
            registered_.assign(p.parameters, p.parameters + p.count);
            table_[ax12::Registered] = 1;
        }
        break;
    case dxl::Instruction::Action:
        if (registered_.empty()) {
            error = dxl::ErrorInstruction;  // ACTION without REG_WRITE (e-Manual, "Error", bit 6)
        } else {
            error = write(registered_[0], registered_.data() + 1, static_cast<uint8_t>(registered_.size() - 1));
            registered_.clear();
            table_[ax12::Registered] = 0;
        }
        break;
    case dxl::Instruction::FactoryReset:
        // Every setting back, the ID to 1 (e-Manual, "Factory Reset"); it answers under its old ID first.
        if (!broadcast && level == 2) answer(statusErrors(), nullptr, 0, us);
        factoryDefaults(1);
        powerOn();
        return;
    case dxl::Instruction::SyncWrite: {
        if (!broadcast || p.count < 2) return;
        const uint8_t address = p.parameters[0], length = p.parameters[1];
        // Each entry is its ID and `length` data bytes (e-Manual, "Sync Write"): one cut short by the packet's end
        // is ignored, as its last byte would be the checksum.
        for (size_t at = 2; length > 0 && at + length < size_t{p.count}; at += length + 1)
            if (p.parameters[at] == id()) write(address, p.parameters + at + 1, length);
        return;  // never answered
    }
    default: error = dxl::ErrorInstruction; break;
    }
    if (!broadcast && level == 2) answer(statusErrors() | error, nullptr, 0, us);
}

void Ax12Servo::updateMoving() {
    const double error = word(ax12::GoalPosition) - position_;
    const uint8_t margin = error > 0 ? table_[ax12::CcwComplianceMargin] : table_[ax12::CwComplianceMargin];
    table_[ax12::Moving] = std::fabs(error) > margin + 0.5 ? 1 : 0;
}

void Ax12Servo::update(double seconds, double loadNm, double resistNm, double otherAmps) {
    if (!powered_) return;
    volts_ = physics_.supplyVolts - physics_.supplyResistanceOhms * (current_ + otherAmps);
    const double holding = physics_.holdingTorqueNm * word(ax12::TorqueLimit) / 1023.0;
    const bool torqueOn = table_[ax12::TorqueEnable] != 0 && holding > 0;
    const double error = word(ax12::GoalPosition) - position_;
    const double dir = error > 0 ? 1 : -1;
    const double margin = error > 0 ? table_[ax12::CcwComplianceMargin] : table_[ax12::CwComplianceMargin];
    const double slope = error > 0 ? table_[ax12::CcwComplianceSlope] : table_[ax12::CwComplianceSlope];
    const bool driving = torqueOn && std::fabs(error) > margin + 0.5;

    // The drive: full torque outside the compliance slope, falling off linearly inside it, never below Punch.
    double drive = 0;
    if (driving) drive = std::max(std::min(1.0, (std::fabs(error) - margin) / slope), word(ax12::Punch) / 1023.0);
    // What the servo must give: against the load and any resistance in the direction it moves, or the load itself
    // when it holds. Speed falls linearly with the torque it has left (the motor's torque-speed line).
    const double against = driving ? -dir * loadNm + resistNm : std::fabs(loadNm);
    const double left = driving && holding > 0 ? drive - against / holding : 0;
    const double noLoad = physics_.noLoadRpmAt12V * volts_ / 12.0 * kUnitsPerSecondPerRpm;
    speed_ = left > 0 ? dir * noLoad * left : 0;
    const uint16_t cap = word(ax12::MovingSpeed) & 0x3FF;
    if (cap != 0) {
        const double limit = cap * kSpeedUnitRpm * kUnitsPerSecondPerRpm;
        speed_ = std::max(-limit, std::min(limit, speed_));
    }
    const double before = position_;
    position_ += speed_ * seconds;
    if ((word(ax12::GoalPosition) - position_) * dir < 0) position_ = word(ax12::GoalPosition);  // no overshoot
    position_ = std::max(0.0, std::min(1023.0, position_));
    if (seconds > 0) speed_ = (position_ - before) / seconds;

    // A load it cannot control with its torque: stalled, and after a while the overload error, which the alarm
    // shutdown (Shutdown bit 5, set from the factory) answers with Torque Limit 0.
    const bool overloaded = torqueOn && against > holding;
    overloadSeconds_ = overloaded ? overloadSeconds_ + seconds : 0;
    if (overloadSeconds_ >= kOverloadSeconds) overload_ = true;

    double applied = 0;  // the torque it gives, N m
    if (torqueOn) applied = left > 0 || !driving ? std::min(holding, std::max(0.0, against)) : holding * drive;
    const double fraction = applied / physics_.holdingTorqueNm;
    current_ = torqueOn ? 0.05 + physics_.stallCurrentAmps * fraction : 0.02;
    temperature_ += (physics_.ambientCelsius + physics_.heatingCelsiusAtFullLoad * fraction * fraction - temperature_) *
                    std::min(1.0, seconds / physics_.thermalSeconds);
    if (statusErrors() & table_[ax12::Shutdown]) setWord(ax12::TorqueLimit, 0);

    // The present values (e-Manual, "Present Position", "Present Speed", "Present Load": bit 10 is clockwise,
    // towards lower positions).
    const bool pushesClockwise = driving ? dir < 0 : loadNm > 0;
    const uint16_t load = static_cast<uint16_t>(std::lround(std::min(1.0, fraction) * 1023));
    setWord(ax12::PresentPosition, static_cast<uint16_t>(std::lround(position_)));
    const double rpm = std::fabs(speed_) / kUnitsPerSecondPerRpm;
    const uint16_t speedValue = static_cast<uint16_t>(std::min(1023.0, std::round(rpm / kSpeedUnitRpm)));
    setWord(ax12::PresentSpeed, static_cast<uint16_t>(speedValue | (speed_ < 0 ? ax12::kDirectionBit : 0)));
    setWord(ax12::PresentLoad, static_cast<uint16_t>(load | (load != 0 && pushesClockwise ? ax12::kDirectionBit : 0)));
    table_[ax12::PresentVoltage] = static_cast<uint8_t>(std::lround(std::max(0.0, volts_) * 10));
    table_[ax12::PresentTemperature] = static_cast<uint8_t>(std::lround(temperature_));
    updateMoving();
}

}  // namespace firmware
}  // namespace crawlerlab
