// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Typed messages of the robot link and their payload layouts (the tables in
// docs/protocol.md). One tagged struct for all of them: the firmware keeps a
// single Message on its stack, the host builds one per command.
#include "core/protocol/wire.h"

namespace crawlerlab {
namespace core {
namespace protocol {

/** Frame types. A response carries the type of its command; docs/protocol.md gives every layout. */
enum class MessageType : uint8_t {
    Hello = 0x01,
    GetStatus = 0x02,
    StartWalking = 0x03,
    StopWalking = 0x04,
    ReadTable = 0x05,
    WriteTableBegin = 0x06,
    WriteTableChunk = 0x07,
    WriteTableCommit = 0x08,
    SetGamma = 0x09,
    SetEpsilon = 0x0A,
    SetAlpha = 0x0B,
    ReadCounter = 0x0C,
    ResetCounter = 0x0D,
    SetTelemetry = 0x0E,
    Telemetry = 0x0F,
    RemoteStep = 0x10,
    SetAlgorithm = 0x11,
    ResetLearning = 0x12,
    SaveToEeprom = 0x13,
    SetExploration = 0x14,
    SetSeed = 0x15,
    GetServoStatus = 0x16,
};
const uint8_t kLastMessageType = 0x16;

/** Whether `type` is a message this codec knows (1..kLastMessageType). */
bool isKnownMessageType(uint8_t type);

/** The robot's tables. R holds int16 rewards in encoder counts; V and Q hold Q16.16 values. */
enum class TableId : uint8_t { Rewards = 0, Values = 1, QValues = 2 };

/** Bytes per element of a table on the wire; 0 for an unknown table. */
uint8_t tableElementSize(uint8_t table);

enum class Algorithm : uint8_t { ValueIteration = 0, QLearning = 1 };

/**
 * The robot's exploration rule (SetExploration): the paper's epsilon-greedy, or the counter rule of
 * core/exploration.h in the units of the reward range seen so far (the default after a reset where the robot has
 * the capability CapExploration).
 */
enum class Exploration : uint8_t { EpsilonGreedy = 0, Counter = 1 };

/** Bits of HelloInfo::capabilities. */
enum Capability : uint16_t {
    CapValueIteration = 0x0001,
    CapQLearning = 0x0002,
    CapTelemetry = 0x0004,
    CapRemoteStepping = 0x0008,
    CapEeprom = 0x0010,
    CapExploration = 0x0020,  ///< the counter rule (SetExploration 1) and the running mean of r(s,a)
    CapServoBus = 0x0040,     ///< servos on a bus that report back (the lab robot's AX-12s): GetServoStatus
    CapCrc32 = 0x0080,        ///< the CRC-32 frame check, used after a Hello that offered it
};

/** Bits of the Hello command's optional byte: the frame checks the host offers (docs/protocol.md). */
enum CheckOffer : uint8_t { OfferCrc32 = 0x01 };

/** Which robot answers: the Hello's optional last byte (absent: the prototype). */
enum class RobotKind : uint8_t {
    Prototype = 0,  ///< the ATmega32 crawler with hobby servos (never sent: a 13-byte Hello means it)
    Lab = 1,        ///< the laboratory crawler: ATmega644P, AX-12 servo bus, belt encoder
};

/** Encoding identifiers in HelloInfo, so that a later firmware can change them and the host notices. */
const uint8_t kRewardEncodingInt16Counts = 1;  ///< int16, encoder counts
const uint8_t kValueEncodingQ16_16 = 1;        ///< int32, value * 65536
const uint8_t kParameterEncodingQ1_15 = 1;     ///< uint16, value * 32768, 0..0x8000

/** Error codes of a NAK. */
enum class ErrorCode : uint8_t {
    UnknownType = 1,
    BadLength = 2,
    OutOfRange = 3,    ///< detail: which field (1-based, in payload order)
    Busy = 4,          ///< not now, e.g. a remote step while walking on board
    NoTransfer = 5,    ///< a chunk or commit without WriteTableBegin of that table
    OutOfOrder = 6,    ///< detail: the element offset the robot expects next
    Incomplete = 7,    ///< commit before all elements arrived; detail: the next expected offset
    ChecksumMismatch = 8,
    Unsupported = 9,   ///< the firmware lacks the capability
    BadVersion = 10,   ///< the command's protocol version is not the robot's
    ServoFault = 11,   ///< a move ended in a servo fault (lab robot); detail: ServoFaultKind << 8 | servo ID
};
const uint8_t kLastErrorCode = 11;

struct HelloInfo {
    uint8_t protocolVersion;
    uint8_t firmwareMajor, firmwareMinor, firmwarePatch;
    uint8_t rows, cols;
    uint16_t capabilities;
    uint8_t maxPayload;
    uint8_t rewardEncoding, valueEncoding, parameterEncoding;
    uint8_t robotKind;  ///< RobotKind; Prototype when the Hello has no robot-kind byte
};

/** Bits of StatusInfo::mode. */
enum StatusMode : uint8_t { ModeWalking = 0x01, ModeTelemetry = 0x02, ModeCounterExploration = 0x04 };

struct StatusInfo {
    uint8_t mode;
    uint8_t algorithm;
    uint16_t gamma, epsilon, alpha;  ///< Q1.15
    int32_t counter;
    uint32_t steps;
    uint16_t state;
};

/** ReadTable request: `count` elements from element `offset`. */
struct TableRange {
    uint8_t table;
    uint16_t offset;
    uint16_t count;
};

/** WriteTableBegin: the whole table, `count` elements, and the CRC-16 of their little-endian bytes. */
struct TableBegin {
    uint8_t table;
    uint16_t count;
    uint16_t crc;
};

/** A chunk (ReadTable response, WriteTableChunk request). `data` views little-endian elements. */
struct TableChunk {
    uint8_t table;
    uint16_t offset;
    uint16_t count;       ///< elements in `data`
    const uint8_t* data;  ///< count * tableElementSize(table) bytes, owned by the frame or the sender
};

/** One step of the robot: Telemetry frames and the RemoteStep response. */
struct StepReport {
    uint32_t step;
    uint16_t state;
    uint8_t action;
    uint16_t nextState;
    int16_t reward;  ///< encoder counts
    int32_t counter;
};

/** Why a move of the lab robot's servos did not complete (docs/protocol.md, "Servo status"). */
enum class ServoFaultKind : uint8_t {
    None = 0,
    NoAnswer = 1,    ///< a servo did not answer after every retry
    Overload = 2,    ///< a servo reported the overload error: the load exceeded its torque
    Stalled = 3,     ///< a servo stopped short of its goal, or the move took too long
    ServoError = 4,  ///< a servo reported another error bit (voltage, temperature, angle, range, instruction)
};
const uint8_t kLastServoFaultKind = 4;

/** Bits of ServoReading::flags. */
enum ServoFlag : uint8_t { ServoAnswering = 0x01, ServoTorqueOn = 0x02, ServoMoving = 0x04 };

/** One servo as the robot last read it; 9 bytes on the wire. */
struct ServoReading {
    uint8_t id;
    uint8_t error;        ///< its last status packet's error byte (core/dynamixel StatusError bits)
    uint8_t flags;        ///< ServoFlag bits
    uint16_t position;    ///< 0..1023 over 0..300 degrees
    int16_t load;         ///< -1023..1023, 0.1 % of the maximum torque, clockwise negative
    uint8_t voltage;      ///< 0.1 V
    uint8_t temperature;  ///< degrees Celsius
};
const uint8_t kServoReadingSize = 9;
const uint8_t kMaxServos = 4;
/** The layout of the GetServoStatus payload this codec reads and writes. */
const uint8_t kServoStatusLayout = 1;

/**
 * The GetServoStatus response (and, unsolicited, the robot's report of a fault): the bus counters, the last
 * fault and `count` readings, which stay in their wire form in `readings` (owned by the frame or the sender).
 */
struct ServoStatusInfo {
    uint8_t layout;  ///< kServoStatusLayout
    uint8_t count;   ///< servos, at most kMaxServos
    uint16_t faults;    ///< moves that ended in a fault since power-on
    uint16_t timeouts;  ///< servo answers that did not come in time
    uint16_t retries;   ///< bus transactions sent again
    uint8_t lastFault;  ///< ServoFaultKind
    uint8_t lastFaultServo;
    uint8_t lastFaultError;  ///< the servo's error byte with the fault
    const uint8_t* readings;  ///< count * kServoReadingSize bytes
};

/** Reading `i` of a servo status. */
ServoReading servoReading(const ServoStatusInfo& status, uint8_t i);
/** Writes a reading in its wire form (kServoReadingSize bytes), for the robot's ServoStatusInfo::readings. */
void writeServoReading(uint8_t* out, const ServoReading& reading);

struct ErrorReport {
    uint8_t code;  ///< ErrorCode
    uint16_t detail;
};

/**
 * A message: header fields and the payload of its type and direction. Which member is valid follows from
 * `type` and `flags` (see payloadKind() in messages.cpp and the table in docs/protocol.md).
 */
struct Message {
    MessageType type;
    uint8_t seq;
    uint8_t flags;
    union {
        HelloInfo hello;
        StatusInfo status;
        TableRange range;
        TableBegin begin;
        TableChunk chunk;
        uint8_t table;      ///< WriteTableCommit
        uint16_t parameter; ///< SetGamma, SetEpsilon, SetAlpha (Q1.15)
        int32_t counter;    ///< ReadCounter response
        uint8_t enabled;    ///< SetTelemetry
        uint8_t action;     ///< RemoteStep request
        uint8_t algorithm;  ///< SetAlgorithm
        uint8_t exploration;  ///< SetExploration (Exploration)
        uint32_t seed;        ///< SetSeed
        StepReport step;    ///< Telemetry, RemoteStep response
        ErrorReport error;  ///< any NAK
        ServoStatusInfo servos;  ///< GetServoStatus response, or unsolicited (a fault report)
        uint8_t offer;      ///< Hello command: CheckOffer bits (0: none, and no payload byte)
    };

    bool isResponse() const { return (flags & FlagResponse) != 0; }
    bool isNak() const { return (flags & FlagNak) != 0; }
    bool hasMore() const { return (flags & FlagMore) != 0; }
};

/**
 * Interprets a checked frame. Fails with UnknownType, BadLength (payload size wrong for the type and
 * direction) or OutOfRange (e.g. a parameter above 1.0, an action above 3); such frames are not applied.
 * A chunk's data points into the frame's buffer.
 */
Status parseMessage(const FrameView& frame, Message& out);

/**
 * Encodes a message into a complete wire frame ending in `check`; its size, or 0 if it is invalid or does not
 * fit.
 */
size_t encodeMessage(const Message& message, uint8_t* out, size_t capacity, FrameCheck check = FrameCheck::Crc16);

// Builders. Commands carry the host's sequence number; responses copy their command's.

/** A message with every payload byte zero (the union's largest member is cleared). */
Message makeMessage(MessageType type, uint8_t seq, uint8_t flags);

/** A command without payload (Hello, GetStatus, StartWalking, StopWalking, ReadCounter, ResetCounter, ...). */
Message makeCommand(MessageType type, uint8_t seq);
/** The host's Hello offering the frame checks `offer` (CheckOffer bits; 0 is the plain Hello). */
Message makeHello(uint8_t seq, uint8_t offer);
Message makeReadTable(uint8_t seq, TableId table, uint16_t offset, uint16_t count);
Message makeWriteTableBegin(uint8_t seq, TableId table, uint16_t count, uint16_t crc);
/** WriteTableChunk (a command) or, with `response`, a ReadTable chunk; `data` must outlive the message. */
Message makeTableChunk(uint8_t seq, bool response, TableId table, uint16_t offset, uint16_t count,
                       const uint8_t* data);
Message makeWriteTableCommit(uint8_t seq, TableId table);
Message makeSetGamma(uint8_t seq, uint16_t gammaQ15);
Message makeSetEpsilon(uint8_t seq, uint16_t epsilonQ15);
Message makeSetAlpha(uint8_t seq, uint16_t alphaQ15);
Message makeSetTelemetry(uint8_t seq, bool enabled);
Message makeRemoteStep(uint8_t seq, uint8_t action);
Message makeSetAlgorithm(uint8_t seq, Algorithm algorithm);
Message makeSetExploration(uint8_t seq, Exploration rule);
Message makeSetSeed(uint8_t seq, uint32_t seed);

/** An empty ACK of a command. */
Message makeAck(MessageType type, uint8_t seq);
Message makeNak(MessageType type, uint8_t seq, ErrorCode code, uint16_t detail = 0);
Message makeHelloReply(uint8_t seq, const HelloInfo& info);
Message makeStatusReply(uint8_t seq, const StatusInfo& info);
Message makeCounterReply(uint8_t seq, int32_t counter);
Message makeStepReply(uint8_t seq, const StepReport& report);
/** An unsolicited telemetry frame; `seq` is the robot's own telemetry count (mod 256) to reveal losses. */
Message makeTelemetry(uint8_t seq, const StepReport& report);
Message makeServoStatusReply(uint8_t seq, const ServoStatusInfo& status);
/** The robot's unsolicited report of a servo fault; `seq` is its own count of such reports (mod 256). */
Message makeServoFaultReport(uint8_t seq, const ServoStatusInfo& status);

/** Fixed-point conversions of the wire encodings. */
const uint16_t kQ15One = 0x8000;
uint16_t toQ15(float x);  ///< clamps to [0, 1], rounds to nearest
inline float fromQ15(uint16_t q) { return static_cast<float>(q) / 32768.0f; }
int32_t toQ16_16(float x);  ///< clamps to the int32 range, rounds to nearest
inline float fromQ16_16(int32_t q) { return static_cast<float>(q) / 65536.0f; }

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab
