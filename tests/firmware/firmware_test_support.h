// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Host-side helpers shared by the firmware tests: encode commands, decode the
// robot's byte stream into messages (chunk data copied out of the decoder).
#include <cstdint>
#include <vector>

#include "core/protocol/frame_decoder.h"
#include "core/protocol/messages.h"

namespace firmware_test {

namespace proto = crawlerlab::core::protocol;

struct Reply {
    proto::Message message;
    std::vector<uint8_t> data;  ///< a chunk's element bytes, a servo status's readings
};

inline std::vector<uint8_t> encode(const proto::Message& m) {
    std::vector<uint8_t> out(proto::kMaxWireSize);
    out.resize(proto::encodeMessage(m, out.data(), out.size()));
    return out;
}

/** Decodes a byte stream; frames that fail are skipped, as the host does. */
class ReplyDecoder {
public:
    ReplyDecoder() : decoder_(buffer_, sizeof buffer_) {}

    std::vector<Reply> push(const std::vector<uint8_t>& bytes) {
        std::vector<Reply> out;
        for (uint8_t b : bytes) {
            if (!decoder_.push(b)) continue;
            Reply r;
            if (proto::parseMessage(decoder_.frame(), r.message) != proto::Status::Ok) continue;
            if (r.message.type == proto::MessageType::ReadTable && r.message.isResponse() && !r.message.isNak()) {
                const proto::TableChunk& c = r.message.chunk;
                r.data.assign(c.data, c.data + c.count * proto::tableElementSize(c.table));
                r.message.chunk.data = nullptr;
            }
            if (r.message.type == proto::MessageType::GetServoStatus && !r.message.isNak() &&
                (r.message.isResponse() || (r.message.flags & proto::FlagUnsolicited))) {
                const proto::ServoStatusInfo& v = r.message.servos;
                r.data.assign(v.readings, v.readings + v.count * proto::kServoReadingSize);
                r.message.servos.readings = nullptr;  // it pointed into the decoder's buffer; use data
            }
            out.push_back(r);
        }
        return out;
    }

    const proto::LinkCounters& counters() const { return decoder_.counters(); }

private:
    uint8_t buffer_[proto::kMaxBodySize];
    proto::FrameDecoder decoder_;
};

}  // namespace firmware_test
