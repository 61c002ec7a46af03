// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/messages.h"

namespace crawlerlab {
namespace core {
namespace protocol {

Message makeMessage(MessageType type, uint8_t seq, uint8_t flags) {
    Message m;
    // Every byte zero, whichever payload member is the largest: no uninitialised bytes in any view.
    uint8_t* bytes = reinterpret_cast<uint8_t*>(&m);
    for (size_t i = 0; i < sizeof m; ++i) bytes[i] = 0;
    m.type = type;
    m.seq = seq;
    m.flags = flags;
    return m;
}

Message makeCommand(MessageType type, uint8_t seq) { return makeMessage(type, seq, 0); }

Message makeHello(uint8_t seq, uint8_t offer) {
    Message m = makeMessage(MessageType::Hello, seq, 0);
    m.offer = offer;
    return m;
}

Message makeReadTable(uint8_t seq, TableId table, uint16_t offset, uint16_t count) {
    Message m = makeMessage(MessageType::ReadTable, seq, 0);
    m.range = TableRange{static_cast<uint8_t>(table), offset, count};
    return m;
}

Message makeWriteTableBegin(uint8_t seq, TableId table, uint16_t count, uint16_t crc) {
    Message m = makeMessage(MessageType::WriteTableBegin, seq, 0);
    m.begin = TableBegin{static_cast<uint8_t>(table), count, crc};
    return m;
}

Message makeTableChunk(uint8_t seq, bool response, TableId table, uint16_t offset, uint16_t count,
                       const uint8_t* data) {
    Message m = response ? makeMessage(MessageType::ReadTable, seq, FlagResponse)
                         : makeMessage(MessageType::WriteTableChunk, seq, 0);
    m.chunk = TableChunk{static_cast<uint8_t>(table), offset, count, data};
    return m;
}

Message makeWriteTableCommit(uint8_t seq, TableId table) {
    Message m = makeMessage(MessageType::WriteTableCommit, seq, 0);
    m.table = static_cast<uint8_t>(table);
    return m;
}

namespace {
Message makeParameter(MessageType type, uint8_t seq, uint16_t value) {
    Message m = makeMessage(type, seq, 0);
    m.parameter = value;
    return m;
}
}  // namespace

Message makeSetGamma(uint8_t seq, uint16_t gammaQ15) { return makeParameter(MessageType::SetGamma, seq, gammaQ15); }
Message makeSetEpsilon(uint8_t seq, uint16_t epsilonQ15) {
    return makeParameter(MessageType::SetEpsilon, seq, epsilonQ15);
}
Message makeSetAlpha(uint8_t seq, uint16_t alphaQ15) { return makeParameter(MessageType::SetAlpha, seq, alphaQ15); }

Message makeSetTelemetry(uint8_t seq, bool enabled) {
    Message m = makeMessage(MessageType::SetTelemetry, seq, 0);
    m.enabled = enabled ? 1 : 0;
    return m;
}

Message makeRemoteStep(uint8_t seq, uint8_t action) {
    Message m = makeMessage(MessageType::RemoteStep, seq, 0);
    m.action = action;
    return m;
}

Message makeSetAlgorithm(uint8_t seq, Algorithm algorithm) {
    Message m = makeMessage(MessageType::SetAlgorithm, seq, 0);
    m.algorithm = static_cast<uint8_t>(algorithm);
    return m;
}

Message makeSetExploration(uint8_t seq, Exploration rule) {
    Message m = makeMessage(MessageType::SetExploration, seq, 0);
    m.exploration = static_cast<uint8_t>(rule);
    return m;
}

Message makeSetSeed(uint8_t seq, uint32_t seed) {
    Message m = makeMessage(MessageType::SetSeed, seq, 0);
    m.seed = seed;
    return m;
}

Message makeAck(MessageType type, uint8_t seq) { return makeMessage(type, seq, FlagResponse); }

Message makeNak(MessageType type, uint8_t seq, ErrorCode code, uint16_t detail) {
    Message m = makeMessage(type, seq, FlagResponse | FlagNak);
    m.error = ErrorReport{static_cast<uint8_t>(code), detail};
    return m;
}

Message makeHelloReply(uint8_t seq, const HelloInfo& info) {
    Message m = makeMessage(MessageType::Hello, seq, FlagResponse);
    m.hello = info;
    return m;
}

Message makeStatusReply(uint8_t seq, const StatusInfo& info) {
    Message m = makeMessage(MessageType::GetStatus, seq, FlagResponse);
    m.status = info;
    return m;
}

Message makeCounterReply(uint8_t seq, int32_t counter) {
    Message m = makeMessage(MessageType::ReadCounter, seq, FlagResponse);
    m.counter = counter;
    return m;
}

Message makeStepReply(uint8_t seq, const StepReport& report) {
    Message m = makeMessage(MessageType::RemoteStep, seq, FlagResponse);
    m.step = report;
    return m;
}

Message makeTelemetry(uint8_t seq, const StepReport& report) {
    Message m = makeMessage(MessageType::Telemetry, seq, FlagUnsolicited);
    m.step = report;
    return m;
}

Message makeServoStatusReply(uint8_t seq, const ServoStatusInfo& status) {
    Message m = makeMessage(MessageType::GetServoStatus, seq, FlagResponse);
    m.servos = status;
    return m;
}

Message makeServoFaultReport(uint8_t seq, const ServoStatusInfo& status) {
    Message m = makeMessage(MessageType::GetServoStatus, seq, FlagUnsolicited);
    m.servos = status;
    return m;
}

uint16_t toQ15(float x) {
    if (!(x > 0)) return 0;  // also NaN
    if (x >= 1) return kQ15One;
    return static_cast<uint16_t>(x * 32768.0f + 0.5f);
}

int32_t toQ16_16(float x) {
    const float scaled = x * 65536.0f;
    if (!(scaled == scaled)) return 0;
    if (scaled >= 2147483520.0f) return INT32_MAX;  // the largest float below 2^31
    if (scaled <= -2147483648.0f) return INT32_MIN;
    return static_cast<int32_t>(scaled < 0 ? scaled - 0.5f : scaled + 0.5f);
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab
