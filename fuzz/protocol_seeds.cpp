// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Writes the protocol fuzz target's seed corpus: one valid frame of every
// message type and direction (made with the codec's own builders), two whole
// table transfers, and a few damaged frames, one file each. Usage:
//   build-fuzz/bin/protocol_seeds fuzz/corpus/protocol
#include <cstdio>
#include <string>
#include <vector>

#include "core/protocol/table_transfer.h"

namespace {

namespace proto = crawlerlab::core::protocol;
using Bytes = std::vector<uint8_t>;

Bytes encode(const proto::Message& m) {
    uint8_t wire[proto::kMaxWireSize];
    const size_t length = proto::encodeMessage(m, wire, sizeof wire);
    if (length == 0) {
        std::fprintf(stderr, "protocol_seeds: message type %d does not encode\n", static_cast<int>(m.type));
        std::exit(1);
    }
    return Bytes(wire, wire + length);
}

Bytes concat(const std::vector<Bytes>& parts) {
    Bytes all;
    for (const Bytes& p : parts) all.insert(all.end(), p.begin(), p.end());
    return all;
}

bool write(const std::string& dir, const std::string& name, const Bytes& bytes) {
    const std::string path = dir + "/" + name + ".bin";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    const bool ok = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (f && std::fclose(f) != 0) return false;
    if (!ok) std::fprintf(stderr, "protocol_seeds: cannot write %s\n", path.c_str());
    return ok;
}

/** A whole table write (Begin with its CRC, chunks, Commit), as RobotLink::writeTable() sends it. */
Bytes tableWrite(proto::TableId table, uint16_t count, size_t maxPayload) {
    Bytes image(size_t{count} * proto::tableElementSize(static_cast<uint8_t>(table)));
    for (size_t i = 0; i < image.size(); ++i) image[i] = static_cast<uint8_t>(i * 37 + 11);
    proto::TableSender sender(table, image.data(), 0, count, maxPayload);
    uint8_t seq = 20;
    std::vector<Bytes> frames = {encode(proto::makeWriteTableBegin(seq++, table, count, sender.crc()))};
    while (!sender.done()) frames.push_back(encode(sender.next(seq++, false)));
    frames.push_back(encode(proto::makeWriteTableCommit(seq, table)));
    return concat(frames);
}

/** A table read: the request and the robot's chunks (FlagMore on all but the last). */
Bytes tableRead(proto::TableId table, uint16_t offset, uint16_t count) {
    Bytes image((size_t{offset} + count) * proto::tableElementSize(static_cast<uint8_t>(table)));
    for (size_t i = 0; i < image.size(); ++i) image[i] = static_cast<uint8_t>(i * 13 + 5);
    proto::TableSender sender(table, image.data(), offset, static_cast<uint16_t>(offset + count), proto::kMinPayload);
    std::vector<Bytes> frames = {encode(proto::makeReadTable(40, table, offset, count))};
    while (!sender.done()) frames.push_back(encode(sender.next(40, true)));
    return concat(frames);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: protocol_seeds OUTPUT-FOLDER\n");
        return 2;
    }
    const std::string dir = argv[1];
    using proto::MessageType;
    bool ok = true;
    // Every command, with a valid payload where it has one.
    for (uint8_t t = 1; t <= proto::kLastMessageType; ++t) {
        if (!proto::isKnownMessageType(t)) continue;  // a number assigned to a message not implemented yet
        const MessageType type = static_cast<MessageType>(t);
        proto::Message m = proto::makeCommand(type, t);
        const uint8_t data[8] = {1, 2, 3, 4, 5, 6, 7, 8};
        switch (type) {
        case MessageType::ReadTable: m = proto::makeReadTable(t, proto::TableId::Values, 3, 40); break;
        case MessageType::WriteTableBegin:
            m = proto::makeWriteTableBegin(t, proto::TableId::Rewards, 100, 0x1234);
            break;
        case MessageType::WriteTableChunk:
            m = proto::makeTableChunk(t, false, proto::TableId::Rewards, 0, 4, data);
            break;
        case MessageType::WriteTableCommit: m = proto::makeWriteTableCommit(t, proto::TableId::QValues); break;
        case MessageType::SetGamma: m = proto::makeSetGamma(t, proto::toQ15(0.9f)); break;
        case MessageType::SetEpsilon: m = proto::makeSetEpsilon(t, proto::toQ15(0.1f)); break;
        case MessageType::SetAlpha: m = proto::makeSetAlpha(t, proto::kQ15One); break;
        case MessageType::SetTelemetry: m = proto::makeSetTelemetry(t, true); break;
        case MessageType::RemoteStep: m = proto::makeRemoteStep(t, 2); break;
        case MessageType::SetAlgorithm: m = proto::makeSetAlgorithm(t, proto::Algorithm::QLearning); break;
        case MessageType::SetExploration: m = proto::makeSetExploration(t, proto::Exploration::Counter); break;
        case MessageType::SetSeed: m = proto::makeSetSeed(t, 0x12345678u); break;
        case MessageType::Telemetry: continue;  // never a command
        default: break;
        }
        ok &= write(dir, "command-" + std::to_string(t), encode(m));
        // Its empty ACK (a ReadTable is answered with chunks instead, below).
        if (type != MessageType::ReadTable)
            ok &= write(dir, "ack-" + std::to_string(t), encode(proto::makeAck(type, t)));
    }
    ok &= write(dir, "nak-out-of-order",
                encode(proto::makeNak(MessageType::WriteTableChunk, 9, proto::ErrorCode::OutOfOrder, 48)));
    ok &= write(dir, "nak-bad-version", encode(proto::makeNak(MessageType::Hello, 1, proto::ErrorCode::BadVersion)));
    const proto::HelloInfo hello = {1, 0, 3, 1, 5, 5, 0x1F, 64, 1, 1, 1, uint8_t(proto::RobotKind::Prototype)};
    ok &= write(dir, "reply-hello", encode(proto::makeHelloReply(1, hello)));
    const proto::HelloInfo lab = {1, 0, 4, 0, 10, 10, 0x5F, 64, 1, 1, 1, uint8_t(proto::RobotKind::Lab)};
    ok &= write(dir, "reply-hello-lab", encode(proto::makeHelloReply(1, lab)));
    // The lab robot's two AX-12s, the second one silent after a stall.
    uint8_t readings[2 * proto::kServoReadingSize];
    proto::writeServoReading(readings, {1, 0, proto::ServoAnswering | proto::ServoTorqueOn, 512, -230, 121, 38});
    proto::writeServoReading(readings + proto::kServoReadingSize, {2, 0x20, 0, 300, 1023, 119, 41});
    const proto::ServoStatusInfo servos = {proto::kServoStatusLayout, 2, 3, 7, 12, 3, 2, 0x20, readings};
    ok &= write(dir, "reply-servo-status", encode(proto::makeServoStatusReply(3, servos)));
    ok &= write(dir, "servo-fault-report", encode(proto::makeServoFaultReport(4, servos)));
    const proto::StatusInfo status = {
        proto::ModeWalking | proto::ModeTelemetry, 1, 0x7333, 0x0CCD, 0x4000, -1234, 56789, 12};
    ok &= write(dir, "reply-status", encode(proto::makeStatusReply(2, status)));
    ok &= write(dir, "reply-counter", encode(proto::makeCounterReply(12, -70000)));
    const proto::StepReport step = {1000, 12, 3, 13, -45, 123456};
    ok &= write(dir, "reply-step", encode(proto::makeStepReply(16, step)));
    ok &= write(dir, "telemetry", encode(proto::makeTelemetry(200, step)));
    ok &= write(dir, "read-values", tableRead(proto::TableId::Values, 0, 25));
    ok &= write(dir, "read-q-middle", tableRead(proto::TableId::QValues, 10, 30));
    ok &= write(dir, "write-rewards", tableWrite(proto::TableId::Rewards, 100, proto::kMinPayload));
    ok &= write(dir, "write-values-full-payload", tableWrite(proto::TableId::Values, 25, proto::kMaxPayload));
    // A retried command: the same bytes twice (the robot answers the second from its duplicate filter).
    const Bytes gamma = encode(proto::makeSetGamma(7, 0x7000));
    ok &= write(dir, "retry-set-gamma", concat({gamma, gamma}));
    // Damage: a flipped CRC bit, a lost byte, a wrong version, a reserved flag, garbage, an overlong frame.
    Bytes bad = encode(proto::makeReadTable(3, proto::TableId::Rewards, 0, 10));
    bad[bad.size() - 2] ^= 0x01;
    ok &= write(dir, "damaged-crc", bad);
    Bytes lost = encode(proto::makeStatusReply(2, status));
    lost.erase(lost.begin() + 6);
    ok &= write(dir, "damaged-lost-byte", lost);
    ok &= write(dir, "damaged-then-good", concat({lost, encode(proto::makeCommand(MessageType::GetStatus, 3))}));
    Bytes version = {0x00, 0x07, 0x81, 0x05, 0x00, 0x00, 0x00};  // version 2, COBS-stuffed, no valid CRC
    ok &= write(dir, "damaged-version", version);
    ok &= write(dir, "garbage", Bytes{0x00, 0x13, 0xFF, 0x42, 0x00, 0x01, 0x01, 0x00, 0xFE, 0x02});
    Bytes overlong(300, 0x55);
    overlong.front() = 0x00;
    overlong[1] = 0xFF;
    ok &= write(dir, "overlong", overlong);
    return ok ? 0 : 1;
}
