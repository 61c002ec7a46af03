// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The host's end of the robot link (docs/protocol.md): stop-and-wait commands
// with sequence numbers, the documented timeouts and retries, chunked table
// transfers and the link statistics. Synchronous, for the CLI and tests; the
// bytes go through a RobotTransport, so the whole protocol logic runs without
// a serial port (tests plug in the virtual crawler directly).
#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/protocol/frame_decoder.h"
#include "core/protocol/table_transfer.h"
#include "robotlink/servo_status.h"

namespace crawlerlab::robot {

namespace proto = core::protocol;

/** Where the bytes go: a serial port, a pseudo-terminal, or a simulation in-process. */
class RobotTransport {
public:
    virtual ~RobotTransport() = default;
    /** Sends every byte; false when the port is gone. */
    virtual bool write(const uint8_t* data, size_t length) = 0;
    /** Waits at most `timeoutMs` for bytes and appends what arrived; false when the port is gone. */
    virtual bool read(std::vector<uint8_t>& out, int timeoutMs) = 0;
    /** Milliseconds on the transport's clock (a simulation's clock is its simulated time). */
    virtual double nowMs() const = 0;
    /** The line rate, for the timeout formula. */
    virtual int baudRate() const { return 19200; }
};

/** The policy of docs/protocol.md, "Reliability"; `retries` may be raised for a very noisy radio. */
struct LinkOptions {
    int baseTimeoutMs = 100;   ///< plus two line times of command and response
    int retries = 5;           ///< re-sends of an unanswered command before the link counts as lost
    int busyDelayMs = 200;     ///< wait before asking again after a Busy NAK
    int moveTimeoutMs = 1500;  ///< added to a RemoteStep's timeout: the answer comes when the move has ended
    bool offerCrc32 = true;    ///< the Hello offers the CRC-32 frame check (false: a host of before it)
};

struct LinkStats {
    uint64_t framesGood = 0;     ///< checked frames received
    uint64_t framesBad = 0;      ///< frames the decoder dropped (COBS, size, CRC, length, header) or could not parse
    uint64_t framesRetried = 0;  ///< commands sent again after a timeout
    uint64_t naks = 0;
    uint64_t telemetry = 0;      ///< telemetry frames received
    uint64_t telemetryLost = 0;  ///< gaps in the telemetry's own sequence numbers
    uint64_t servoFaults = 0;    ///< the lab robot's fault reports received
    uint64_t bytesSent = 0, bytesReceived = 0;
    double seconds = 0;  ///< since the link was made
    double bytesPerSecond() const { return seconds > 0 ? (bytesSent + bytesReceived) / seconds : 0; }
};

/** A command that did not complete. Disconnected: no answer after every retry, or the port went away. */
class LinkError : public std::runtime_error {
public:
    enum class Kind { Disconnected, Nak, Protocol };
    LinkError(Kind kind, const std::string& what, uint8_t code = 0, uint16_t detail = 0)
        : std::runtime_error(what), kind(kind), code(code), detail(detail) {}
    /** Why a Disconnected link was given up (its `code`): the words the GUI translates. */
    enum Lost : uint8_t { PortWentAway = 0, NoAnswer = 1, NoAnswerToReads = 2 };
    Kind kind;
    uint8_t code;     ///< ErrorCode of a NAK; Lost of a Disconnected
    uint16_t detail;  ///< a NAK's detail; the attempts (or table reads) of a Disconnected without an answer
};

/** The name of a NAK code ("OutOfRange", ...), for messages. */
std::string errorName(uint8_t code);

class RobotLink {
public:
    explicit RobotLink(RobotTransport& transport, LinkOptions options = {});

    /**
     * Starts the session (clears the robot's duplicate filter), learns its grid and payload limit and negotiates
     * the frame check: the CRC-32 with a robot that announces CapCrc32, else the CRC-16.
     */
    proto::HelloInfo hello();
    const proto::HelloInfo& info() const { return hello_; }
    /** The check of every frame after the Hello. */
    proto::FrameCheck frameCheck() const { return check_; }
    uint16_t tableSize(proto::TableId table) const;

    proto::StatusInfo status();
    /** A command answered by an empty ACK: StartWalking, StopWalking, ResetCounter, ResetLearning, SaveToEeprom. */
    void simple(proto::MessageType type);
    /** SetGamma, SetEpsilon or SetAlpha with a Q1.15 value. */
    void setParameter(proto::MessageType type, uint16_t q15);
    void setAlgorithm(proto::Algorithm algorithm);
    /** SetExploration: epsilon-greedy or the counter rule (the robot NAKs Unsupported without CapExploration). */
    void setExploration(proto::Exploration rule);
    /** SetSeed: the seed of the robot's exploration random numbers. */
    void setSeed(uint32_t seed);
    void setTelemetry(bool enabled);
    int32_t readCounter();

    /** The whole table as its little-endian wire image. */
    std::vector<uint8_t> readTable(proto::TableId table);
    /** Writes the whole table (Begin with its CRC, chunks, Commit); the robot applies it only if it arrived intact. */
    void writeTable(proto::TableId table, const std::vector<uint8_t>& bytes);

    /** RemoteStep: the robot executes `action` (0..3) and reports state, next state and reward; it does not learn. */
    proto::StepReport remoteStep(uint8_t action);

    /** The next telemetry frame within `timeoutMs`; false if none came. */
    bool nextTelemetry(proto::StepReport& report, int timeoutMs);

    /** The lab robot's servos (GetServoStatus); the prototype refuses it (a NAK Unsupported, as a LinkError). */
    ServoStatus servoStatus();
    /** A fault report the robot sent on its own (with telemetry on) since the last call; false if none. */
    bool nextServoFault(ServoStatus& report);

    LinkStats stats() const;

private:
    struct Outcome {
        proto::Message message;  ///< the response (a chunk's data is not kept)
        int attempts;
    };
    Outcome transact(const proto::Message& command, size_t responsePayload, int extraTimeoutMs = 0);
    /** The check of attempt `attempt` (0-based) of `command`: a Hello tries both, the check last in use first. */
    proto::FrameCheck attemptCheck(const proto::Message& command, int attempt) const;
    int timeoutMs(size_t commandBytes, size_t responseBytes) const;
    /** Receives until `accept` takes a frame or `deadline`; false on timeout. Throws when the port is gone. */
    bool receive(double deadline, const std::function<bool(const proto::Message&)>& accept);
    void onTelemetry(const proto::Message& m);
    void onServoFault(const proto::Message& m);
    uint8_t nextSeq() { return seq_++; }
    void adapt(int attempts);

    RobotTransport& transport_;
    LinkOptions options_;
    proto::HelloInfo hello_{};
    uint8_t seq_ = 1;
    uint8_t body_[proto::kMaxBodySize];
    proto::FrameDecoder decoder_;
    proto::FrameCheck check_ = proto::FrameCheck::Crc16;  ///< what the last Hello negotiated
    std::vector<uint8_t> pending_;  ///< bytes read but not yet decoded (after the frame a wait was waiting for)
    size_t pendingAt_ = 0;
    std::deque<proto::StepReport> telemetry_;
    std::deque<ServoStatus> servoFaults_;
    int lastTelemetrySeq_ = -1;
    bool stopOnTelemetry_ = false;  ///< receive() returns at a telemetry frame (nextTelemetry)
    int cleanTransfers_ = 0;
    uint64_t parseErrors_ = 0;
    /** The last response that passed the wire's checks and failed its layout (status Ok: none since cleared). */
    proto::FrameHeader malformedHeader_{};
    proto::Status malformedStatus_ = proto::Status::Ok;
    // Shrinks after a retry and grows after clean transfers: on a noisy radio short frames get through.
    uint16_t chunkPayload_ = proto::kMinPayload;
    LinkStats stats_;
    double startMs_;
};

}  // namespace crawlerlab::robot
