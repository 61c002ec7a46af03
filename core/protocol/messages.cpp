// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/messages.h"

namespace crawlerlab {
namespace core {
namespace protocol {
namespace {

/** Which member of Message a (type, direction) pair carries. */
enum class Kind : uint8_t {
    Invalid, Empty, Hello, Status, Range, Begin, Chunk, Table, Parameter, Counter, Enabled, Action, Algorithm,
    Exploration, Seed, Step, Error, Servos,
    Offer  // the Hello command: nothing, or the byte of frame checks the host offers
};

// A Hello of the prototype has 13 bytes; one more, the robot kind, follows from robots that have another kind.
const uint8_t kHelloSize = 13, kHelloWithKindSize = 14, kStatusSize = 18, kRangeSize = 5, kBeginSize = 5,
              kChunkHeaderSize = 3, kStepSize = 15, kErrorSize = 3, kServoStatusHeaderSize = 11;

Kind payloadKind(MessageType type, uint8_t flags) {
    const bool response = (flags & FlagResponse) != 0;
    const bool unsolicited = (flags & FlagUnsolicited) != 0;
    if (!isKnownMessageType(static_cast<uint8_t>(type))) return Kind::Invalid;
    // Unsolicited frames are telemetry and fault reports; telemetry is never anything else.
    if (unsolicited || type == MessageType::Telemetry) {
        if (!unsolicited || response) return Kind::Invalid;
        return type == MessageType::Telemetry ? Kind::Step
             : type == MessageType::GetServoStatus ? Kind::Servos : Kind::Invalid;
    }
    // Only a table read answers in several frames.
    if ((flags & FlagMore) != 0 && (type != MessageType::ReadTable || (flags & FlagNak) != 0)) return Kind::Invalid;
    if ((flags & FlagNak) != 0) return Kind::Error;
    if (response) {
        switch (type) {
        case MessageType::Hello: return Kind::Hello;
        case MessageType::GetStatus: return Kind::Status;
        case MessageType::ReadTable: return Kind::Chunk;
        case MessageType::ReadCounter: return Kind::Counter;
        case MessageType::RemoteStep: return Kind::Step;
        case MessageType::GetServoStatus: return Kind::Servos;
        default: return Kind::Empty;
        }
    }
    switch (type) {
    case MessageType::ReadTable: return Kind::Range;
    case MessageType::WriteTableBegin: return Kind::Begin;
    case MessageType::WriteTableChunk: return Kind::Chunk;
    case MessageType::WriteTableCommit: return Kind::Table;
    case MessageType::SetGamma:
    case MessageType::SetEpsilon:
    case MessageType::SetAlpha: return Kind::Parameter;
    case MessageType::SetTelemetry: return Kind::Enabled;
    case MessageType::RemoteStep: return Kind::Action;
    case MessageType::SetAlgorithm: return Kind::Algorithm;
    case MessageType::SetExploration: return Kind::Exploration;
    case MessageType::SetSeed: return Kind::Seed;
    case MessageType::Hello: return Kind::Offer;
    default: return Kind::Empty;
    }
}

/** The fixed payload size of a kind; chunks (variable) are checked separately. */
uint8_t fixedSize(Kind kind) {
    switch (kind) {
    case Kind::Hello: return kHelloSize;
    case Kind::Status: return kStatusSize;
    case Kind::Range: return kRangeSize;
    case Kind::Begin: return kBeginSize;
    case Kind::Table:
    case Kind::Enabled:
    case Kind::Action:
    case Kind::Algorithm:
    case Kind::Exploration: return 1;
    case Kind::Parameter: return 2;
    case Kind::Counter:
    case Kind::Seed: return 4;
    case Kind::Step: return kStepSize;
    case Kind::Error: return kErrorSize;
    default: return 0;
    }
}

void parseStep(const uint8_t* p, StepReport& s) {
    s.step = readU32(p);
    s.state = readU16(p + 4);
    s.action = p[6];
    s.nextState = readU16(p + 7);
    s.reward = readI16(p + 9);
    s.counter = readI32(p + 11);
}

Status parseServoStatus(const uint8_t* p, uint8_t n, ServoStatusInfo& out) {
    out = ServoStatusInfo{p[0], p[1], readU16(p + 2), readU16(p + 4), readU16(p + 6), p[8], p[9], p[10],
                          p + kServoStatusHeaderSize};
    if (n != kServoStatusHeaderSize + out.count * kServoReadingSize) return Status::BadLength;
    if (out.layout != kServoStatusLayout || out.count > kMaxServos || out.lastFault > kLastServoFaultKind ||
        (out.lastFaultError & 0x80) != 0)
        return Status::OutOfRange;
    for (uint8_t i = 0; i < out.count; ++i) {
        const ServoReading r = servoReading(out, i);
        if ((r.error & 0x80) != 0 || (r.flags & ~(ServoAnswering | ServoTorqueOn | ServoMoving)) != 0 ||
            r.position > 1023 || r.load > 1023 || r.load < -1023)
            return Status::OutOfRange;
    }
    return Status::Ok;
}

void writeStep(FrameWriter& w, const StepReport& s) {
    w.putU32(s.step);
    w.putU16(s.state);
    w.put(s.action);
    w.putU16(s.nextState);
    w.putU16(static_cast<uint16_t>(s.reward));
    w.putU32(static_cast<uint32_t>(s.counter));
}

}  // namespace

bool isKnownMessageType(uint8_t type) {
    return type != 0 && type <= kLastMessageType;
}

ServoReading servoReading(const ServoStatusInfo& status, uint8_t i) {
    const uint8_t* p = status.readings + i * kServoReadingSize;
    return ServoReading{p[0], p[1], p[2], readU16(p + 3), readI16(p + 5), p[7], p[8]};
}

void writeServoReading(uint8_t* out, const ServoReading& r) {
    out[0] = r.id;
    out[1] = r.error;
    out[2] = r.flags;
    writeU16(out + 3, r.position);
    writeU16(out + 5, static_cast<uint16_t>(r.load));
    out[7] = r.voltage;
    out[8] = r.temperature;
}

uint8_t tableElementSize(uint8_t table) {
    return table == static_cast<uint8_t>(TableId::Rewards) ? 2
         : table <= static_cast<uint8_t>(TableId::QValues) ? 4 : 0;
}

Status parseMessage(const FrameView& frame, Message& out) {
    const MessageType type = static_cast<MessageType>(frame.header.type);
    const Kind kind = payloadKind(type, frame.header.flags);
    if (kind == Kind::Invalid)
        return isKnownMessageType(frame.header.type) ? Status::BadFlags : Status::UnknownType;
    const uint8_t* p = frame.payload;
    const uint8_t n = frame.payloadLength;
    const bool sizeFits = kind == Kind::Chunk    ? n > kChunkHeaderSize
                        : kind == Kind::Servos ? n >= kServoStatusHeaderSize
                        : kind == Kind::Hello  ? n == kHelloSize || n == kHelloWithKindSize
                        : kind == Kind::Offer  ? n <= 1
                                               : n == fixedSize(kind);
    if (!sizeFits) return Status::BadLength;
    out = makeMessage(type, frame.header.seq, frame.header.flags);
    switch (kind) {
    case Kind::Hello:
        out.hello = HelloInfo{p[0], p[1], p[2], p[3], p[4], p[5], readU16(p + 6), p[8], p[9], p[10], p[11],
                              n == kHelloWithKindSize ? p[13] : static_cast<uint8_t>(RobotKind::Prototype)};
        // p[12] is reserved (zero) so that the layout has room for one more encoding without a version bump.
        // The prototype is the robot without a kind byte: a kind byte of 0 would be a second spelling of it.
        if (n == kHelloWithKindSize && p[13] == static_cast<uint8_t>(RobotKind::Prototype)) return Status::OutOfRange;
        break;
    case Kind::Offer:
        out.offer = n == 1 ? p[0] : 0;
        // No offer is the Hello without payload, which every robot knows; a zero byte would be a second spelling.
        if (n == 1 && p[0] == 0) return Status::OutOfRange;
        break;
    case Kind::Status:
        out.status = StatusInfo{p[0], p[1], readU16(p + 2), readU16(p + 4), readU16(p + 6), readI32(p + 8),
                                readU32(p + 12), readU16(p + 16)};
        if (out.status.algorithm > 1 || out.status.gamma > kQ15One || out.status.epsilon > kQ15One ||
            out.status.alpha > kQ15One)
            return Status::OutOfRange;
        break;
    case Kind::Range:
        out.range = TableRange{p[0], readU16(p + 1), readU16(p + 3)};
        if (tableElementSize(p[0]) == 0 || out.range.count == 0) return Status::OutOfRange;
        break;
    case Kind::Begin:
        out.begin = TableBegin{p[0], readU16(p + 1), readU16(p + 3)};
        if (tableElementSize(p[0]) == 0 || out.begin.count == 0) return Status::OutOfRange;
        break;
    case Kind::Chunk: {
        const uint8_t size = tableElementSize(p[0]);
        if (size == 0) return Status::OutOfRange;
        const uint8_t bytes = static_cast<uint8_t>(n - kChunkHeaderSize);
        if (bytes % size != 0) return Status::BadLength;
        out.chunk = TableChunk{p[0], readU16(p + 1), static_cast<uint16_t>(bytes / size), p + kChunkHeaderSize};
        break;
    }
    case Kind::Table:
        out.table = p[0];
        if (tableElementSize(p[0]) == 0) return Status::OutOfRange;
        break;
    case Kind::Parameter:
        out.parameter = readU16(p);
        if (out.parameter > kQ15One) return Status::OutOfRange;
        break;
    case Kind::Counter: out.counter = readI32(p); break;
    case Kind::Enabled:
        out.enabled = p[0];
        if (p[0] > 1) return Status::OutOfRange;
        break;
    case Kind::Action:
        out.action = p[0];
        if (p[0] > 3) return Status::OutOfRange;
        break;
    case Kind::Algorithm:
        out.algorithm = p[0];
        if (p[0] > 1) return Status::OutOfRange;
        break;
    case Kind::Exploration:
        out.exploration = p[0];
        if (p[0] > static_cast<uint8_t>(Exploration::Counter)) return Status::OutOfRange;
        break;
    case Kind::Seed: out.seed = readU32(p); break;
    case Kind::Step:
        parseStep(p, out.step);
        if (out.step.action > 3) return Status::OutOfRange;
        break;
    case Kind::Error:
        out.error = ErrorReport{p[0], readU16(p + 1)};
        if (p[0] == 0 || p[0] > kLastErrorCode) return Status::OutOfRange;
        break;
    case Kind::Servos: return parseServoStatus(p, n, out.servos);
    default: break;
    }
    return Status::Ok;
}

size_t encodeMessage(const Message& m, uint8_t* out, size_t capacity, FrameCheck check) {
    const Kind kind = payloadKind(m.type, m.flags);
    if (kind == Kind::Invalid || (m.flags & ~kKnownFlags) != 0) return 0;
    FrameWriter w(out, capacity, check);
    w.begin(FrameHeader{static_cast<uint8_t>(m.type), m.seq, m.flags});
    switch (kind) {
    case Kind::Hello: {
        const HelloInfo& h = m.hello;
        const uint8_t bytes[] = {h.protocolVersion, h.firmwareMajor, h.firmwareMinor, h.firmwarePatch, h.rows, h.cols};
        w.put(bytes, sizeof bytes);
        w.putU16(h.capabilities);
        const uint8_t more[] = {h.maxPayload, h.rewardEncoding, h.valueEncoding, h.parameterEncoding, 0};
        w.put(more, sizeof more);
        if (h.robotKind != static_cast<uint8_t>(RobotKind::Prototype)) w.put(h.robotKind);
        break;
    }
    case Kind::Status:
        w.put(m.status.mode);
        w.put(m.status.algorithm);
        w.putU16(m.status.gamma);
        w.putU16(m.status.epsilon);
        w.putU16(m.status.alpha);
        w.putU32(static_cast<uint32_t>(m.status.counter));
        w.putU32(m.status.steps);
        w.putU16(m.status.state);
        break;
    case Kind::Range:
        w.put(m.range.table);
        w.putU16(m.range.offset);
        w.putU16(m.range.count);
        break;
    case Kind::Begin:
        w.put(m.begin.table);
        w.putU16(m.begin.count);
        w.putU16(m.begin.crc);
        break;
    case Kind::Chunk: {
        const size_t bytes = static_cast<size_t>(m.chunk.count) * tableElementSize(m.chunk.table);
        if (bytes == 0 || bytes + kChunkHeaderSize > kMaxPayload) return 0;
        w.put(m.chunk.table);
        w.putU16(m.chunk.offset);
        w.put(m.chunk.data, bytes);
        break;
    }
    case Kind::Offer:
        if (m.offer != 0) w.put(m.offer);
        break;
    case Kind::Table: w.put(m.table); break;
    case Kind::Parameter: w.putU16(m.parameter); break;
    case Kind::Counter: w.putU32(static_cast<uint32_t>(m.counter)); break;
    case Kind::Enabled: w.put(m.enabled); break;
    case Kind::Action: w.put(m.action); break;
    case Kind::Algorithm: w.put(m.algorithm); break;
    case Kind::Exploration: w.put(m.exploration); break;
    case Kind::Seed: w.putU32(m.seed); break;
    case Kind::Step: writeStep(w, m.step); break;
    case Kind::Error:
        w.put(m.error.code);
        w.putU16(m.error.detail);
        break;
    case Kind::Servos: {
        const ServoStatusInfo& s = m.servos;
        if (s.count > kMaxServos) return 0;
        w.put(s.layout);
        w.put(s.count);
        w.putU16(s.faults);
        w.putU16(s.timeouts);
        w.putU16(s.retries);
        w.put(s.lastFault);
        w.put(s.lastFaultServo);
        w.put(s.lastFaultError);
        w.put(s.readings, size_t{s.count} * kServoReadingSize);
        break;
    }
    default: break;
    }
    return w.finish();
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab
