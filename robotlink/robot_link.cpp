// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robotlink/robot_link.h"

#include <algorithm>

namespace crawlerlab::robot {

namespace {
const char* const kErrorNames[] = {"?",          "UnknownType", "BadLength",  "OutOfRange",       "Busy",
                                   "NoTransfer", "OutOfOrder",  "Incomplete", "ChecksumMismatch", "Unsupported",
                                   "BadVersion", "ServoFault"};
// Delimiters, COBS code, header, length, CRC-16 and CRC-32 (docs/protocol.md, "Link budget").
const size_t kFrameWire = 12;

/** Why parseMessage() refused a frame that passed the wire's checks. */
std::string malformedReason(proto::Status status) {
    switch (status) {
    case proto::Status::UnknownType: return "unknown message type";
    case proto::Status::BadLength: return "wrong payload length";
    case proto::Status::OutOfRange: return "a field out of range";
    default: return "status " + std::to_string(static_cast<int>(status));
    }
}
}  // namespace

std::string errorName(uint8_t code) {
    return code <= proto::kLastErrorCode ? kErrorNames[code] : "error " + std::to_string(code);
}

RobotLink::RobotLink(RobotTransport& transport, LinkOptions options)
    : transport_(transport), options_(options), decoder_(body_, sizeof body_), startMs_(transport.nowMs()) {}

int RobotLink::timeoutMs(size_t commandBytes, size_t responseBytes) const {
    const double line = 2.0 * static_cast<double>(commandBytes + responseBytes) * 10.0 * 1000.0 / transport_.baudRate();
    return options_.baseTimeoutMs + static_cast<int>(line);
}

void RobotLink::onTelemetry(const proto::Message& m) {
    ++stats_.telemetry;
    if (lastTelemetrySeq_ >= 0) stats_.telemetryLost += static_cast<uint8_t>(m.seq - lastTelemetrySeq_ - 1);
    lastTelemetrySeq_ = m.seq;
    telemetry_.push_back(m.step);
    if (telemetry_.size() > 1000) telemetry_.pop_front();  // nobody reads them: keep the newest
}

void RobotLink::onServoFault(const proto::Message& m) {
    ++stats_.servoFaults;
    servoFaults_.push_back(servoStatusFrom(m.servos));  // its readings are still in the decoder's buffer
    if (servoFaults_.size() > 100) servoFaults_.pop_front();
}

bool RobotLink::receive(double deadline, const std::function<bool(const proto::Message&)>& accept) {
    for (;;) {
        while (pendingAt_ < pending_.size()) {
            const uint8_t byte = pending_[pendingAt_++];
            if (!decoder_.push(byte)) continue;
            proto::Message m;
            const proto::Status parsed = proto::parseMessage(decoder_.frame(), m);
            if (parsed != proto::Status::Ok) {
                ++parseErrors_;  // checked but meaningless to us: dropped like a damaged frame, and remembered
                if (decoder_.frame().header.flags & proto::FlagResponse) {
                    malformedHeader_ = decoder_.frame().header;
                    malformedStatus_ = parsed;
                }
                continue;
            }
            if (m.type == proto::MessageType::Telemetry && (m.flags & proto::FlagUnsolicited)) {
                onTelemetry(m);
                if (stopOnTelemetry_) return true;
                continue;
            }
            if (m.type == proto::MessageType::GetServoStatus && (m.flags & proto::FlagUnsolicited)) {
                onServoFault(m);
                continue;
            }
            // The chunk's data lives in the decoder's buffer: `accept` must use it before the next push.
            if (accept(m)) return true;
        }
        pending_.clear();
        pendingAt_ = 0;
        const double left = deadline - transport_.nowMs();
        if (left <= 0) return false;
        if (!transport_.read(pending_, std::max(1, static_cast<int>(left))))
            throw LinkError(LinkError::Kind::Disconnected, "disconnected: the serial port went away");
        stats_.bytesReceived += pending_.size();
    }
}

proto::FrameCheck RobotLink::attemptCheck(const proto::Message& command, int attempt) const {
    // A Hello offering the CRC-32 may find the robot on either check (an earlier session may have left it on the
    // CRC-32, or a lost answer to this Hello): its attempts alternate, the check last in use first.
    if (command.type != proto::MessageType::Hello || command.offer == 0 || attempt % 2 == 0) return check_;
    return check_ == proto::FrameCheck::Crc32 ? proto::FrameCheck::Crc16 : proto::FrameCheck::Crc32;
}

RobotLink::Outcome RobotLink::transact(const proto::Message& command, size_t responsePayload, int extraTimeoutMs) {
    uint8_t frame[proto::kMaxWireSize];
    proto::Message current = command;
    // Alternating Hellos get twice the attempts, so that each check is tried as often as any other command.
    const bool alternating = command.type == proto::MessageType::Hello && command.offer;
    const int attempts = (options_.retries + 1) * (alternating ? 2 : 1);
    // "12 attempts" where --retries 5 promises 6 would read as a miscount: say the split.
    const std::string eachCheck =
        alternating ? " (" + std::to_string(options_.retries + 1) + " with each frame check)" : std::string();
    for (;;) {
        Outcome outcome{proto::makeMessage(current.type, current.seq, 0), 0};
        malformedStatus_ = proto::Status::Ok;
        bool answered = false;
        while (!answered) {
            if (outcome.attempts >= attempts) {
                // A robot that answers what this host cannot read is not silent: say which.
                if (malformedStatus_ != proto::Status::Ok && malformedHeader_.seq == current.seq &&
                    malformedHeader_.type == static_cast<uint8_t>(current.type))
                    throw LinkError(LinkError::Kind::Protocol,
                                    "malformed reply (" + malformedReason(malformedStatus_) + ") to message type " +
                                        std::to_string(static_cast<int>(current.type)) + " after " +
                                        std::to_string(outcome.attempts) + " attempts" + eachCheck);
                throw LinkError(
                    LinkError::Kind::Disconnected,
                    "disconnected: no answer after " + std::to_string(outcome.attempts) + " attempts" + eachCheck,
                    LinkError::NoAnswer, static_cast<uint16_t>(outcome.attempts));
            }
            const proto::FrameCheck check = attemptCheck(current, outcome.attempts);
            const size_t length = proto::encodeMessage(current, frame, sizeof frame, check);
            if (length == 0) throw LinkError(LinkError::Kind::Protocol, "cannot encode the command");
            decoder_.setCheck(check);  // the robot answers with the check of the frame it understood
            const int timeout = timeoutMs(length, responsePayload + kFrameWire) + extraTimeoutMs;
            if (outcome.attempts > 0) ++stats_.framesRetried;
            ++outcome.attempts;
            // A retry is the identical frame: the robot's duplicate filter answers it without executing it twice.
            if (!transport_.write(frame, length))
                throw LinkError(LinkError::Kind::Disconnected, "disconnected: the serial port went away");
            stats_.bytesSent += length;
            answered = receive(transport_.nowMs() + timeout, [&](const proto::Message& m) {
                if (!m.isResponse() || m.seq != current.seq || m.type != current.type) return false;  // stale
                outcome.message = m;
                return true;
            });
        }
        const proto::Message& r = outcome.message;
        if (!r.isNak()) return outcome;
        ++stats_.naks;
        if (r.error.code == static_cast<uint8_t>(proto::ErrorCode::ServoFault))
            throw LinkError(LinkError::Kind::Nak,
                            "servo fault: " + describeServoFault(static_cast<uint8_t>(r.error.detail >> 8),
                                                                 static_cast<uint8_t>(r.error.detail & 0xFF)),
                            r.error.code, r.error.detail);
        if (r.error.code != static_cast<uint8_t>(proto::ErrorCode::Busy))
            throw LinkError(LinkError::Kind::Nak, "the robot refused: " + errorName(r.error.code), r.error.code,
                            r.error.detail);
        // The robot cached its Busy answer for this frame: ask again under a new sequence number.
        receive(transport_.nowMs() + options_.busyDelayMs, [](const proto::Message&) { return false; });
        current.seq = nextSeq();
    }
}

proto::HelloInfo RobotLink::hello() {
    const uint8_t offer = options_.offerCrc32 ? proto::OfferCrc32 : 0;
    Outcome o{proto::makeMessage(proto::MessageType::Hello, 0, 0), 0};
    try {
        o = transact(proto::makeHello(nextSeq(), offer), 14);
    } catch (const LinkError& e) {
        // Firmware from before the CRC-32 knows only the Hello without payload: it refuses the offer.
        if (offer == 0 || e.kind != LinkError::Kind::Nak || e.code != static_cast<uint8_t>(proto::ErrorCode::BadLength))
            throw;
        check_ = proto::FrameCheck::Crc16;
        o = transact(proto::makeHello(nextSeq(), 0), 14);
    }
    const bool crc32 = offer != 0 && (o.message.hello.capabilities & proto::CapCrc32) != 0;
    check_ = crc32 ? proto::FrameCheck::Crc32 : proto::FrameCheck::Crc16;
    decoder_.setCheck(check_);
    hello_ = o.message.hello;
    if (hello_.protocolVersion != proto::kProtocolVersion)
        throw LinkError(LinkError::Kind::Protocol,
                        "the robot speaks protocol " + std::to_string(hello_.protocolVersion));
    if (hello_.rewardEncoding != proto::kRewardEncodingInt16Counts ||
        hello_.valueEncoding != proto::kValueEncodingQ16_16 ||
        hello_.parameterEncoding != proto::kParameterEncodingQ1_15)
        throw LinkError(LinkError::Kind::Protocol,
                        "the robot uses table or parameter encodings this host does not know");
    chunkPayload_ = std::min<uint16_t>(hello_.maxPayload, proto::kMaxPayload);
    return hello_;
}

uint16_t RobotLink::tableSize(proto::TableId table) const {
    const uint16_t states = static_cast<uint16_t>(hello_.rows * hello_.cols);
    return table == proto::TableId::Values ? states : static_cast<uint16_t>(states * 4);
}

proto::StatusInfo RobotLink::status() {
    return transact(proto::makeCommand(proto::MessageType::GetStatus, nextSeq()), 18).message.status;
}

void RobotLink::simple(proto::MessageType type) {
    transact(proto::makeCommand(type, nextSeq()), 0);
}

void RobotLink::setParameter(proto::MessageType type, uint16_t q15) {
    proto::Message m = proto::makeSetGamma(nextSeq(), q15);
    m.type = type;  // the three parameter commands share one layout
    transact(m, 0);
}

void RobotLink::setAlgorithm(proto::Algorithm algorithm) {
    transact(proto::makeSetAlgorithm(nextSeq(), algorithm), 0);
}
void RobotLink::setExploration(proto::Exploration rule) {
    transact(proto::makeSetExploration(nextSeq(), rule), 0);
}
void RobotLink::setSeed(uint32_t seed) {
    transact(proto::makeSetSeed(nextSeq(), seed), 0);
}
void RobotLink::setTelemetry(bool enabled) {
    transact(proto::makeSetTelemetry(nextSeq(), enabled), 0);
}
int32_t RobotLink::readCounter() {
    return transact(proto::makeCommand(proto::MessageType::ReadCounter, nextSeq()), 4).message.counter;
}

proto::StepReport RobotLink::remoteStep(uint8_t action) {
    return transact(proto::makeRemoteStep(nextSeq(), action), 15, options_.moveTimeoutMs).message.step;
}

bool RobotLink::nextTelemetry(proto::StepReport& report, int timeoutMs) {
    if (telemetry_.empty()) {
        stopOnTelemetry_ = true;
        try {
            receive(transport_.nowMs() + timeoutMs, [](const proto::Message&) { return false; });
        } catch (...) {
            stopOnTelemetry_ = false;
            throw;
        }
        stopOnTelemetry_ = false;
    }
    if (telemetry_.empty()) return false;
    report = telemetry_.front();
    telemetry_.pop_front();
    return true;
}

ServoStatus RobotLink::servoStatus() {
    const Outcome o = transact(proto::makeCommand(proto::MessageType::GetServoStatus, nextSeq()),
                               11 + proto::kMaxServos * proto::kServoReadingSize);
    // The readings point into the decoder's buffer, which nothing has overwritten since the answer.
    return servoStatusFrom(o.message.servos);
}

bool RobotLink::nextServoFault(ServoStatus& report) {
    if (servoFaults_.empty()) return false;
    report = servoFaults_.front();
    servoFaults_.pop_front();
    return true;
}

LinkStats RobotLink::stats() const {
    LinkStats s = stats_;
    const proto::LinkCounters& c = decoder_.counters();
    s.framesGood = c.framesGood;
    s.framesBad = c.badCobs + c.tooShort + c.tooLong + c.badCrc + c.badLength + c.badHeader + parseErrors_;
    s.seconds = (transport_.nowMs() - startMs_) / 1000.0;
    return s;
}

}  // namespace crawlerlab::robot
