// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// How often a corrupted frame passes the frame check, two ways. Simulation: the
// frames of a robot monitor's refresh (ReadTable of R and V in chunks, GetStatus,
// telemetry, with random table contents) go through a line that corrupts each
// byte with probability p (XOR with a uniform non-zero byte: a UART that reads
// a wrong value), and the decoder counts frames it accepts whose body is not
// the one sent. Analysis: the undetected rate of the same frames from the
// check's linearity (frame_check_analysis.h); "crc32" is the negotiated check,
// the CRC-16 followed by the CRC-32. Usage:
//   crawlerlab_bench_frame_check [--check crc16|crc32] [--frames N] [--corrupt P] [--payload 11..128] [--seed S]
// --payload is the chunks' payload: 64 the prototype's, 128 the lab robot's, 11 the smallest the host asks for.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/frame_check_analysis.h"
#include "core/protocol/frame_decoder.h"
#include "core/protocol/messages.h"
#include "core/protocol/table_transfer.h"
#include "core/rng.h"

namespace proto = crawlerlab::core::protocol;
using crawlerlab::core::Rng;

namespace {

struct Options {
    proto::FrameCheck check = proto::FrameCheck::Crc16;
    double frames = 1e7;
    double corrupt = 0.01;
    unsigned payload = 64;
    uint32_t seed = 1;
};

/** The wire frames of one refresh of the robot panel: R and V read in chunks, the status, two telemetry frames. */
std::vector<std::vector<uint8_t>> refreshFrames(Rng& rng, const Options& o, uint8_t& seq) {
    std::vector<std::vector<uint8_t>> frames;
    auto add = [&](const proto::Message& m) {
        std::vector<uint8_t> wire(proto::kMaxWireSize);
        wire.resize(proto::encodeMessage(m, wire.data(), wire.size(), o.check));
        if (wire.empty()) std::abort();  // a frame the codec cannot write is a bug of this tool
        frames.push_back(wire);
    };
    uint8_t data[proto::kMaxPayload];
    const struct {
        proto::TableId table;
        uint16_t size;
    } tables[] = {{proto::TableId::Rewards, 100}, {proto::TableId::Values, 25}};
    for (const auto& t : tables) {
        const uint8_t s = seq++;
        add(proto::makeReadTable(s, t.table, 0, t.size));
        const uint16_t per = proto::chunkCapacity(t.table, static_cast<uint16_t>(o.payload));
        const uint8_t element = proto::tableElementSize(static_cast<uint8_t>(t.table));
        for (uint16_t offset = 0; offset < t.size; offset = static_cast<uint16_t>(offset + per)) {
            const uint16_t count = static_cast<uint16_t>(t.size - offset < per ? t.size - offset : per);
            // Rewards of a few hundred counts and Q16.16 values: small numbers, many zero bytes.
            for (unsigned i = 0; i < count * element; ++i)
                data[i] = (i % element) < 2 ? static_cast<uint8_t>(rng.next()) : (rng.below(4) == 0 ? 0xFF : 0);
            proto::Message chunk = proto::makeTableChunk(s, true, t.table, offset, count, data);
            if (offset + count < t.size) chunk.flags |= proto::FlagMore;
            add(chunk);
        }
    }
    const uint8_t s = seq++;
    add(proto::makeCommand(proto::MessageType::GetStatus, s));
    add(proto::makeStatusReply(s, proto::StatusInfo{1, 0, 29491, 3277, 16384, static_cast<int32_t>(rng.next() % 5000),
                                                    rng.next() % 100000, static_cast<uint16_t>(rng.below(25))}));
    for (int i = 0; i < 2; ++i)
        add(proto::makeTelemetry(
            seq++, proto::StepReport{rng.next() % 100000, static_cast<uint16_t>(rng.below(25)),
                                     static_cast<uint8_t>(rng.below(4)), static_cast<uint16_t>(rng.below(25)),
                                     static_cast<int16_t>(static_cast<int>(rng.below(600)) - 300),
                                     static_cast<int32_t>(rng.next() % 5000)}));
    return frames;
}

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (!v) return false;
        ++i;
        if (a == "--check" && std::strcmp(v, "crc16") == 0)
            o.check = proto::FrameCheck::Crc16;
        else if (a == "--check" && std::strcmp(v, "crc32") == 0)
            o.check = proto::FrameCheck::Crc32;
        else if (a == "--frames")
            o.frames = std::atof(v);
        else if (a == "--corrupt")
            o.corrupt = std::atof(v);
        else if (a == "--payload")
            o.payload = static_cast<unsigned>(std::atoi(v));
        else if (a == "--seed")
            o.seed = static_cast<uint32_t>(std::atol(v));
        else
            return false;
    }
    // 11 bytes (4 rewards or 2 values) is the smallest chunk the host's adaptation shrinks to on a noisy line.
    return o.frames >= 1 && o.corrupt >= 0 && o.corrupt < 1 && o.payload >= 11 && o.payload <= proto::kMaxPayload;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        std::fprintf(stderr,
                     "usage: crawlerlab_bench_frame_check [--check crc16|crc32] [--frames N] [--corrupt P] "
                     "[--payload 11..128] [--seed S]\n");
        return 2;
    }
    const char* name = o.check == proto::FrameCheck::Crc32 ? "crc16+crc32" : "crc16";
    if (o.check == proto::FrameCheck::Crc32) {
        // The 48-bit bound below holds only if no error polynomial can hide from both checks at once more often
        // than from their product: the generators must have no common factor.
        const uint64_t gcd = FrameCheckAnalysis::gcdGf2(0x11021u, 0x104C11DB7ull);
        std::printf("gcd over GF(2) of the CRC-16's 0x11021 and the CRC-32's 0x104C11DB7: 0x%llx (%s)\n",
                    static_cast<unsigned long long>(gcd),
                    FrameCheckAnalysis::generatorsAreCoprime() ? "coprime: a 48-bit check" : "NOT coprime");
        if (!FrameCheckAnalysis::generatorsAreCoprime()) return 1;
    }
    Rng rng(o.seed);
    uint8_t buffer[proto::kMaxBodySize];
    proto::FrameDecoder decoder(buffer, sizeof buffer);
    decoder.setCheck(o.check);
    const uint32_t threshold = static_cast<uint32_t>(o.corrupt * 4294967296.0);
    uint8_t seq = 0;
    uint64_t refreshes = 0;
    double sent = 0, damaged = 0, accepted = 0, foreign = 0, predicted = 0;
    FrameCheckAnalysis analysis(o.check);
    std::vector<uint8_t> body(proto::kMaxBodySize);
    while (sent < o.frames) {
        const std::vector<std::vector<uint8_t>> frames = refreshFrames(rng, o, seq);
        // The analysis of every 64th refresh: exact per frame, but far slower than the simulation.
        const bool analyse = refreshes++ % 64 == 0;
        for (const std::vector<uint8_t>& wire : frames) {
            size_t bodySize = 0;
            proto::cobsDecode(wire.data() + 1, wire.size() - 2, body.data(), body.size(), bodySize);
            if (analyse) predicted += analysis.undetectedProbability(body.data(), bodySize, o.corrupt) * 64;
            bool hit = false;
            for (uint8_t byte : wire) {
                if (rng.next() < threshold) {
                    byte = static_cast<uint8_t>(byte ^ (1 + rng.below(255)));
                    hit = true;
                }
                if (!decoder.push(byte)) continue;
                ++accepted;
                const proto::FrameView& v = decoder.frame();
                const size_t size = v.payloadLength + proto::frameOverhead(o.check);
                if (size != bodySize || std::memcmp(v.payload - proto::kHeaderSize, body.data(), size) != 0) {
                    ++foreign;
                    std::printf("accepted a corrupted frame: frame %.0f, %zu-byte body, type %u\n", sent, bodySize,
                                v.header.type);
                }
            }
            damaged += hit ? 1 : 0;
            ++sent;
        }
    }
    std::printf(
        "%s, payload %u, %.4g%% of bytes corrupted, seed %u: %.0f frames, %.0f damaged, %.0f accepted, "
        "%.0f accepted with a wrong body\n",
        name, o.payload, o.corrupt * 100, o.seed, sent, damaged, accepted, foreign);
    std::printf("measured: %.3g accepted corrupted frames per frame (1 in %.3g)\n", foreign / sent,
                foreign > 0 ? sent / foreign : 0.0);
    std::printf("analysis: %.3g per frame (1 in %.3g); longest frame of the mix alone: %.3g\n", predicted / sent,
                sent / predicted, analysis.worstSeen());
    return 0;
}
