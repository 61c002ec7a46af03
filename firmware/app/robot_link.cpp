// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The robot's end of the serial link: every command of docs/protocol.md.
// Bytes come from the HAL's receive ring one at a time; a complete, checked
// frame is answered at once (the host waits for it: stop and wait), a retry
// of the last command from the duplicate filter's cache.
#include "core/protocol/table_transfer.h"
#include "firmware/app/robot.h"
#include "firmware/hal/hal.h"

namespace crawlerlab {
namespace firmware {

namespace proto = core::protocol;

namespace {

// Bytes taken from the ring per poll: enough to empty it between two moves, few enough that a flood of
// garbage cannot starve the step machine.
const uint8_t kBytesPerPoll = 32;

bool sameCommand(const proto::FrameView& a, const proto::FrameView& b) {
    return a.header.seq == b.header.seq && a.header.type == b.header.type && a.crc == b.crc;
}

}  // namespace

bool Robot::pollLink() {
    uint8_t byte;
    uint8_t taken = 0;
    while (taken < kBytesPerPoll && hal_uart_read(&byte)) {
        ++taken;
        if (decoder_.push(byte)) handleFrame(decoder_.frame());
    }
    return taken != 0;
}

size_t Robot::send(const proto::Message& message) {
    // Every frame goes out with the check the robot receives with: the one the last Hello negotiated.
    const size_t length = proto::encodeMessage(message, frame_, sizeof frame_, decoder_.check());
    for (size_t i = 0; i < length; ++i)
        while (!hal_uart_write(frame_[i])) {
            // The transmit ring is full: the UDRE interrupt empties it at 1.9 bytes per ms.
        }
    return length;
}

void Robot::reply(const proto::FrameView& command, const proto::Message& response) {
    const size_t length = send(response);
    duplicates_.remember(command, frame_, length);
}

void Robot::acknowledge(const proto::FrameView& command, const proto::Message& m) {
    reply(command, proto::makeAck(m.type, m.seq));
}

void Robot::nak(const proto::FrameView& command, proto::ErrorCode code, uint16_t detail) {
    reply(command, proto::makeNak(static_cast<proto::MessageType>(command.header.type), command.header.seq, code,
                                  detail));
}

void Robot::handleFrame(const proto::FrameView& frame) {
    if (frame.header.flags != 0) return;  // responses and telemetry are the robot's own kinds of frame
    if (remoteMove_ && sameCommand(frame, remoteCommand_)) return;  // its answer comes when the move ends
    if (duplicates_.isRetry(frame)) {
        duplicates_.countRetry();
        const uint8_t* cached = duplicates_.response();
        for (size_t i = 0; i < duplicates_.responseLength(); ++i)
            while (!hal_uart_write(cached[i])) {
            }
        return;
    }
    proto::Message command;
    const proto::Status status = proto::parseMessage(frame, command);
    if (status == proto::Status::Ok) {
        execute(frame, command);
    } else if (status == proto::Status::BadLength) {
        nak(frame, proto::ErrorCode::BadLength);
    } else if (status == proto::Status::OutOfRange) {
        nak(frame, proto::ErrorCode::OutOfRange, 1);
    } else if (status == proto::Status::UnknownType) {
        nak(frame, proto::ErrorCode::UnknownType);  // not encodable for types beyond the table: then silence
    }
}

void Robot::execute(const proto::FrameView& frame, const proto::Message& m) {
    using proto::MessageType;
    switch (m.type) {
    case MessageType::Hello: {
        // The firmware before the CRC-32 knew only the Hello without payload and refused the offer as BadLength.
        if (!kLinkCrc32 && m.offer != 0) return nak(frame, proto::ErrorCode::BadLength);
        duplicates_.forget();  // a new session: no old command may match as a retry
        const uint16_t capabilities =
            static_cast<uint16_t>(proto::CapValueIteration | proto::CapQLearning | proto::CapTelemetry |
                                  proto::CapRemoteStepping | proto::CapEeprom) |
            static_cast<uint16_t>(kCounterExploration ? static_cast<uint16_t>(proto::CapExploration) : 0u) |
            static_cast<uint16_t>(kLabBoard ? static_cast<uint16_t>(proto::CapServoBus) : 0u) |
            static_cast<uint16_t>(kLinkCrc32 ? static_cast<uint16_t>(proto::CapCrc32) : 0u);
        const proto::RobotKind kind = kLabBoard ? proto::RobotKind::Lab : proto::RobotKind::Prototype;
        const proto::HelloInfo info = {proto::kProtocolVersion,        kFirmwareMajor,
                                       kFirmwareMinor,                 kFirmwarePatch,
                                       kRows,                          kCols,
                                       capabilities,                   kLinkPayload,
                                       proto::kRewardEncodingInt16Counts, proto::kValueEncodingQ16_16,
                                       proto::kParameterEncodingQ1_15, static_cast<uint8_t>(kind)};
        // The answer still carries the check the Hello came with; both ends switch after it. A Hello that does
        // not offer the CRC-32 (an old host, or a new session's first try) returns the robot to the CRC-16.
        reply(frame, proto::makeHelloReply(m.seq, info));
        const bool crc32 = kLinkCrc32 && (m.offer & proto::OfferCrc32) != 0;
        const proto::FrameCheck check = crc32 ? proto::FrameCheck::Crc32 : proto::FrameCheck::Crc16;
        // The cached answer has the old check. A retry of this Hello with the new one (a new host's second
        // attempt) has the same CRC-16 and would get it replayed, unreadable: it is answered anew instead.
        if (check != decoder_.check()) duplicates_.forget();
        decoder_.setCheck(check);
        break;
    }
    case MessageType::GetStatus: {
        const LearnerParameters& p = learner_.parameters();
        const bool counterRule = learner_.exploration() == core::CompactRule::Counter;
        const proto::StatusInfo info = {
            static_cast<uint8_t>((walking_ ? proto::ModeWalking : 0) | (telemetry_ ? proto::ModeTelemetry : 0) |
                                 (counterRule ? proto::ModeCounterExploration : 0)),
            p.algorithm,
            p.gamma,
            p.epsilon,
            p.alpha,
            counter(),
            steps_,
            state_};
        reply(frame, proto::makeStatusReply(m.seq, info));
        break;
    }
    case MessageType::StartWalking:
        if (remoteMove_) return nak(frame, proto::ErrorCode::Busy);
        walking_ = true;
        acknowledge(frame, m);
        break;
    case MessageType::StopWalking:
        walking_ = false;  // the current move still ends and is learned from
        acknowledge(frame, m);
        break;
    case MessageType::ReadTable: readTable(m); break;
    case MessageType::WriteTableBegin: {
        const WriteResult r = writer_.begin(learner_, m.begin);
        return r.ok ? acknowledge(frame, m) : nak(frame, r.code, r.detail);
    }
    case MessageType::WriteTableChunk: {
        const WriteResult r = writer_.chunk(m.chunk);
        return r.ok ? acknowledge(frame, m) : nak(frame, r.code, r.detail);
    }
    case MessageType::WriteTableCommit: {
        const WriteResult r = writer_.commit(learner_, m.table);
        return r.ok ? acknowledge(frame, m) : nak(frame, r.code, r.detail);
    }
    case MessageType::SetGamma:
        // gamma = 1 makes Algorithm 1's values grow without bound on a continuing task.
        if (m.parameter >= proto::kQ15One) return nak(frame, proto::ErrorCode::OutOfRange, 1);
        learner_.parameters().gamma = m.parameter;
        acknowledge(frame, m);
        break;
    case MessageType::SetEpsilon:
        learner_.parameters().epsilon = m.parameter;
        acknowledge(frame, m);
        break;
    case MessageType::SetAlpha:
        learner_.parameters().alpha = m.parameter;
        acknowledge(frame, m);
        break;
    case MessageType::ReadCounter: reply(frame, proto::makeCounterReply(m.seq, counter())); break;
    case MessageType::ResetCounter:
        counterBase_ = hal_encoder_count();
        acknowledge(frame, m);
        break;
    case MessageType::SetTelemetry:
        telemetry_ = m.enabled != 0;
        acknowledge(frame, m);
        break;
    case MessageType::RemoteStep:
        // Busy also while the lab robot's servos recover from a fault: the host asks again after a while.
        if (walking_ || moving_ || !joints_.ready()) return nak(frame, proto::ErrorCode::Busy);
        remoteCommand_ = frame;
        remoteMove_ = true;
        startMove(m.action);
        break;
    case MessageType::SetAlgorithm:
        learner_.setAlgorithm(static_cast<proto::Algorithm>(m.algorithm));
        acknowledge(frame, m);
        break;
    case MessageType::SetExploration:
        if (!learner_.setExploration(static_cast<core::CompactRule>(m.exploration)))
            return nak(frame, proto::ErrorCode::Unsupported);
        acknowledge(frame, m);
        break;
    case MessageType::SetSeed:
        rng_.reseed(m.seed);
        acknowledge(frame, m);
        break;
    case MessageType::ResetLearning:
        learner_.resetTables();
        steps_ = 0;
        acknowledge(frame, m);
        break;
    case MessageType::SaveToEeprom:
        learner_.save();
        acknowledge(frame, m);
        break;
    case MessageType::GetServoStatus: {
#if CRAWLER_LAB_BOARD
        proto::ServoStatusInfo status;
        joints_.status(status);
        reply(frame, proto::makeServoStatusReply(m.seq, status));
#else
        nak(frame, proto::ErrorCode::Unsupported);  // hobby servos say nothing back
#endif
        break;
    }
    default: nak(frame, proto::ErrorCode::UnknownType); break;
    }
}

void Robot::readTable(const proto::Message& m) {
    // A burst of chunks is not cached for retries (it does not fit): a repeated ReadTable is simply read again.
    duplicates_.forget();
    const proto::TableRange& range = m.range;
    const uint16_t size = Learner::tableSize(range.table);
    proto::ErrorCode error = proto::ErrorCode::UnknownType;
    uint16_t field = 0;
    if (!learner_.hasTable(range.table)) error = proto::ErrorCode::Unsupported;
    else if (range.offset >= size) error = proto::ErrorCode::OutOfRange, field = 2;
    else if (static_cast<uint32_t>(range.offset) + range.count > size) error = proto::ErrorCode::OutOfRange, field = 3;
    if (error != proto::ErrorCode::UnknownType) {
        send(proto::makeNak(m.type, m.seq, error, field));
        return;
    }
    const uint16_t perChunk = proto::chunkCapacity(static_cast<proto::TableId>(range.table), kLinkPayload);
    const uint16_t end = range.offset + range.count;
    // The chunks are built in the frame decoder's body buffer, not on the stack (64 B that the 10x10 image's
    // stack cannot spare): the command was parsed into `m`, and the next frame's bytes wait in the UART ring
    // until the next poll.
    static_assert(sizeof body_ >= kLinkPayload, "a chunk's data fits the body buffer");
    uint8_t* const data = body_;
    for (uint16_t offset = range.offset; offset < end;) {
        const uint16_t count = end - offset < perChunk ? end - offset : perChunk;
        uint8_t* out = data;
        for (uint16_t i = 0; i < count; ++i) out += learner_.readElement(range.table, offset + i, out);
        proto::Message chunk = proto::makeTableChunk(m.seq, true, static_cast<proto::TableId>(range.table), offset,
                                                     count, data);
        offset += count;
        if (offset < end) chunk.flags |= proto::FlagMore;
        send(chunk);
    }
}

}  // namespace firmware
}  // namespace crawlerlab
