// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Test helpers for the robot link: a message as the "key=value" text of
// tests/data/protocol/vectors.txt, and back; decoding a byte stream.
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/protocol/frame_decoder.h"
#include "core/protocol/messages.h"

namespace protocol_test {

using namespace crawlerlab::core::protocol;

inline const char* const* typeNames() {
    static const char* const names[] = {"",           "Hello",           "GetStatus",       "StartWalking",
                                        "StopWalking", "ReadTable",      "WriteTableBegin", "WriteTableChunk",
                                        "WriteTableCommit", "SetGamma",  "SetEpsilon",      "SetAlpha",
                                        "ReadCounter", "ResetCounter",   "SetTelemetry",    "Telemetry",
                                        "RemoteStep",  "SetAlgorithm",   "ResetLearning",   "SaveToEeprom",
                                        "SetExploration", "SetSeed",     "GetServoStatus"};
    static_assert(sizeof names / sizeof names[0] == kLastMessageType + 1, "a name for every type");
    return names;
}

/** Which payload a message carries, by the same rules as docs/protocol.md (written apart from messages.cpp). */
inline std::string payloadName(MessageType type, uint8_t flags) {
    if (flags & FlagNak) return "error";
    if (type == MessageType::Telemetry) return "step";
    if (flags & (FlagResponse | FlagUnsolicited)) {
        switch (type) {
        case MessageType::Hello: return "hello";
        case MessageType::GetStatus: return "status";
        case MessageType::ReadTable: return "chunk";
        case MessageType::ReadCounter: return "counter";
        case MessageType::RemoteStep: return "step";
        case MessageType::GetServoStatus: return "servos";
        default: return "";
        }
    }
    switch (type) {
    case MessageType::ReadTable: return "range";
    case MessageType::WriteTableBegin: return "begin";
    case MessageType::WriteTableChunk: return "chunk";
    case MessageType::WriteTableCommit: return "table";
    case MessageType::SetGamma:
    case MessageType::SetEpsilon:
    case MessageType::SetAlpha: return "parameter";
    case MessageType::SetTelemetry: return "enabled";
    case MessageType::RemoteStep: return "action";
    case MessageType::SetAlgorithm: return "algorithm";
    case MessageType::SetExploration: return "exploration";
    case MessageType::SetSeed: return "seed";
    default: return "";
    }
}

inline std::string toHex(const uint8_t* p, size_t n, const char* separator = "") {
    std::string s;
    char buf[4];
    for (size_t i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof buf, "%02x", p[i]);
        if (i > 0) s += separator;
        s += buf;
    }
    return s;
}

inline std::vector<uint8_t> fromHex(const std::string& text) {
    std::vector<uint8_t> out;
    std::string digits;
    for (char c : text)
        if (c != ' ') digits += c;
    for (size_t i = 0; i + 1 < digits.size(); i += 2) out.push_back(std::stoi(digits.substr(i, 2), nullptr, 16));
    return out;
}

/** The fields of a message in the vectors file's format. */
inline std::string describe(const Message& m) {
    std::ostringstream s;
    s << "type=" << typeNames()[static_cast<int>(m.type)] << " seq=" << int(m.seq) << " flags=" << int(m.flags);
    const std::string kind = payloadName(m.type, m.flags);
    if (kind == "hello") {
        const HelloInfo& h = m.hello;
        s << " protocol=" << int(h.protocolVersion) << " fw_major=" << int(h.firmwareMajor)
          << " fw_minor=" << int(h.firmwareMinor) << " fw_patch=" << int(h.firmwarePatch) << " rows=" << int(h.rows)
          << " cols=" << int(h.cols) << " caps=" << h.capabilities << " max_payload=" << int(h.maxPayload)
          << " reward_enc=" << int(h.rewardEncoding) << " value_enc=" << int(h.valueEncoding)
          << " param_enc=" << int(h.parameterEncoding);
        if (h.robotKind != 0) s << " robot_kind=" << int(h.robotKind);  // absent from the prototype's hello
    } else if (kind == "servos") {
        const ServoStatusInfo& v = m.servos;
        s << " layout=" << int(v.layout) << " count=" << int(v.count) << " faults=" << v.faults
          << " timeouts=" << v.timeouts << " retries=" << v.retries << " last_fault=" << int(v.lastFault)
          << " last_fault_servo=" << int(v.lastFaultServo) << " last_fault_error=" << int(v.lastFaultError)
          << " readings=" << toHex(v.readings, size_t{v.count} * kServoReadingSize);
    } else if (kind == "status") {
        const StatusInfo& t = m.status;
        s << " mode=" << int(t.mode) << " algorithm=" << int(t.algorithm) << " gamma=" << t.gamma
          << " epsilon=" << t.epsilon << " alpha=" << t.alpha << " counter=" << t.counter << " steps=" << t.steps
          << " state=" << t.state;
    } else if (kind == "range") {
        s << " table=" << int(m.range.table) << " offset=" << m.range.offset << " count=" << m.range.count;
    } else if (kind == "begin") {
        s << " table=" << int(m.begin.table) << " count=" << m.begin.count << " crc=" << m.begin.crc;
    } else if (kind == "chunk") {
        s << " table=" << int(m.chunk.table) << " offset=" << m.chunk.offset << " count=" << m.chunk.count
          << " data=" << toHex(m.chunk.data, m.chunk.count * tableElementSize(m.chunk.table));
    } else if (kind == "table") {
        s << " table=" << int(m.table);
    } else if (kind == "parameter") {
        s << " value=" << m.parameter;
    } else if (kind == "counter") {
        s << " counter=" << m.counter;
    } else if (kind == "enabled") {
        s << " enabled=" << int(m.enabled);
    } else if (kind == "action") {
        s << " action=" << int(m.action);
    } else if (kind == "algorithm") {
        s << " algorithm=" << int(m.algorithm);
    } else if (kind == "exploration") {
        s << " exploration=" << int(m.exploration);
    } else if (kind == "seed") {
        s << " seed=" << m.seed;
    } else if (kind == "step") {
        const StepReport& r = m.step;
        s << " step=" << r.step << " state=" << r.state << " action=" << int(r.action) << " next=" << r.nextState
          << " reward=" << r.reward << " counter=" << r.counter;
    } else if (kind == "error") {
        s << " code=" << int(m.error.code) << " detail=" << m.error.detail;
    }
    return s.str();
}

/** A message from its described fields; chunk data is kept in `storage`, which must outlive the message. */
inline Message buildMessage(const std::string& text, std::vector<uint8_t>& storage) {
    std::map<std::string, std::string> f;
    std::istringstream in(text);
    std::string item;
    while (in >> item) {
        const size_t eq = item.find('=');
        f[item.substr(0, eq)] = item.substr(eq + 1);
    }
    auto n = [&](const char* key) { return std::stol(f.at(key)); };
    int type = 0;
    for (int t = 1; t <= kLastMessageType; ++t)
        if (f.at("type") == typeNames()[t]) type = t;
    Message m = makeMessage(static_cast<MessageType>(type), uint8_t(n("seq")), uint8_t(n("flags")));
    const std::string kind = payloadName(m.type, m.flags);
    if (kind == "hello") {
        m.hello = HelloInfo{uint8_t(n("protocol")), uint8_t(n("fw_major")), uint8_t(n("fw_minor")),
                            uint8_t(n("fw_patch")), uint8_t(n("rows")),     uint8_t(n("cols")),
                            uint16_t(n("caps")),    uint8_t(n("max_payload")), uint8_t(n("reward_enc")),
                            uint8_t(n("value_enc")), uint8_t(n("param_enc")),
                            uint8_t(f.count("robot_kind") ? n("robot_kind") : 0)};
    } else if (kind == "servos") {
        storage = fromHex(f.at("readings"));
        m.servos = ServoStatusInfo{uint8_t(n("layout")),    uint8_t(n("count")),     uint16_t(n("faults")),
                                   uint16_t(n("timeouts")), uint16_t(n("retries")),  uint8_t(n("last_fault")),
                                   uint8_t(n("last_fault_servo")), uint8_t(n("last_fault_error")), storage.data()};
    } else if (kind == "status") {
        m.status = StatusInfo{uint8_t(n("mode")),     uint8_t(n("algorithm")), uint16_t(n("gamma")),
                              uint16_t(n("epsilon")), uint16_t(n("alpha")),    int32_t(n("counter")),
                              uint32_t(n("steps")),   uint16_t(n("state"))};
    } else if (kind == "range") {
        m.range = TableRange{uint8_t(n("table")), uint16_t(n("offset")), uint16_t(n("count"))};
    } else if (kind == "begin") {
        m.begin = TableBegin{uint8_t(n("table")), uint16_t(n("count")), uint16_t(n("crc"))};
    } else if (kind == "chunk") {
        storage = fromHex(f.at("data"));
        m.chunk = TableChunk{uint8_t(n("table")), uint16_t(n("offset")), uint16_t(n("count")), storage.data()};
    } else if (kind == "table") {
        m.table = uint8_t(n("table"));
    } else if (kind == "parameter") {
        m.parameter = uint16_t(n("value"));
    } else if (kind == "counter") {
        m.counter = int32_t(n("counter"));
    } else if (kind == "enabled") {
        m.enabled = uint8_t(n("enabled"));
    } else if (kind == "action") {
        m.action = uint8_t(n("action"));
    } else if (kind == "algorithm") {
        m.algorithm = uint8_t(n("algorithm"));
    } else if (kind == "exploration") {
        m.exploration = uint8_t(n("exploration"));
    } else if (kind == "seed") {
        m.seed = static_cast<uint32_t>(std::stoul(f.at("seed")));
    } else if (kind == "step") {
        m.step = StepReport{uint32_t(n("step")), uint16_t(n("state")), uint8_t(n("action")), uint16_t(n("next")),
                            int16_t(n("reward")), int32_t(n("counter"))};
    } else if (kind == "error") {
        m.error = ErrorReport{uint8_t(n("code")), uint16_t(n("detail"))};
    }
    return m;
}

/** Feeds bytes to a decoder; every good frame is parsed and described ("parse error N" if parsing failed). */
inline std::vector<std::string> decodeAll(FrameDecoder& decoder, const std::vector<uint8_t>& bytes) {
    std::vector<std::string> out;
    for (uint8_t b : bytes) {
        if (!decoder.push(b)) continue;
        Message m;
        const Status status = parseMessage(decoder.frame(), m);
        out.push_back(status == Status::Ok ? describe(m) : "parse error " + std::to_string(int(status)));
    }
    return out;
}

}  // namespace protocol_test
