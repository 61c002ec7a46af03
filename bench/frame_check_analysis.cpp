// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "bench/frame_check_analysis.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace proto = crawlerlab::core::protocol;

uint64_t FrameCheckAnalysis::syndrome(size_t length, size_t position, uint8_t value) const {
    const size_t covered = length - proto::checkSize(check_);
    // The check bytes follow the covered ones in the syndrome's order: CRC-16 in bits 0-15, CRC-32 in 16-47.
    if (position >= covered) return static_cast<uint64_t>(value) << (8 * (position - covered));
    std::vector<uint8_t> e(covered, 0);
    e[position] = value;
    const uint64_t crc16 = proto::crc16(e.data(), covered, 0);  // linear with init 0
    if (check_ == proto::FrameCheck::Crc16) return crc16;
    // The CRC-32's initial value and final XOR add the CRC of zeros of the same length: take it out.
    const std::vector<uint8_t> zeros(covered, 0);
    const uint64_t crc32 = proto::crc32(e.data(), covered) ^ proto::crc32(zeros.data(), covered);
    return crc16 | (crc32 << 16);
}

uint64_t FrameCheckAnalysis::gcdGf2(uint64_t a, uint64_t b) {
    auto degree = [](uint64_t v) {
        int d = -1;
        for (; v != 0; v >>= 1) ++d;
        return d;
    };
    while (b != 0) {
        // a mod b by long division over GF(2): subtracting (XOR) shifted copies of b.
        for (int d = degree(a) - degree(b); a != 0 && d >= 0; d = degree(a) - degree(b)) a ^= b << d;
        const uint64_t t = a;
        a = b;
        b = t;
    }
    return a;
}

bool FrameCheckAnalysis::generatorsAreCoprime() {
    // x^16 + x^12 + x^5 + 1 (CRC-16/CCITT) and the CRC-32's x^32 + ... + 1 (0x04C11DB7 with the x^32 term).
    // Known answers first: x + 1 divides the CRC-16's generator (an even number of terms), and x^3 + 1 is
    // (x + 1)(x^2 + x + 1). A gcd that misses either proves nothing.
    if (gcdGf2(0x11021u, 0x3u) != 0x3u || gcdGf2(0x9u, 0x7u) != 0x7u) return false;
    return gcdGf2(0x11021u, 0x104C11DB7ull) == 1;
}

const std::vector<std::vector<uint16_t>>& FrameCheckAnalysis::sharedSyndromes(size_t length) {
    auto found = shared_.find(length);
    if (found != shared_.end()) return found->second;
    // Every (syndrome, position) of a single damaged byte; equal syndromes at two positions are an undetected pair.
    std::vector<std::pair<uint64_t, uint16_t>> all;
    for (size_t i = 0; i < length; ++i) {
        uint64_t bit[8];
        for (int b = 0; b < 8; ++b) bit[b] = syndrome(length, i, static_cast<uint8_t>(1u << b));
        for (unsigned v = 1; v < 256; ++v) {
            uint64_t s = 0;
            for (int b = 0; b < 8; ++b)
                if (v & (1u << b)) s ^= bit[b];
            all.emplace_back(s, static_cast<uint16_t>(i));
        }
    }
    std::sort(all.begin(), all.end());
    std::vector<std::vector<uint16_t>> shared(length, std::vector<uint16_t>(length, 0));
    for (size_t a = 0; a < all.size();) {
        size_t b = a;
        while (b < all.size() && all[b].first == all[a].first) ++b;
        for (size_t x = a; x < b; ++x)
            for (size_t y = x + 1; y < b; ++y) ++shared[all[x].second][all[y].second];
        a = b;
    }
    return shared_.emplace(length, std::move(shared)).first->second;
}

double FrameCheckAnalysis::undetectedProbability(const uint8_t* body, size_t length, double p) {
    const std::vector<std::vector<uint16_t>>& shared = sharedSyndromes(length);
    const size_t lengthByte = length - proto::checkSize(check_) - 1;
    // Wire bytes: delimiters, code bytes (one per zero of the body, plus one) and the body's non-zero bytes.
    std::vector<size_t> data;
    std::vector<double> weight;
    for (size_t i = 0; i < length; ++i) {
        if (body[i] == 0) continue;
        data.push_back(i);
        weight.push_back(i == lengthByte ? 0.0 : i == 0 ? 63.0 / 254 : i == 2 ? 8.0 / 254 : 1.0);
    }
    const size_t wire = length + 3 + static_cast<size_t>(std::count(body, body + length, 0));
    const double q = 1 - p;
    // A damaged data byte that becomes zero splits the frame (refused): 254 of the 255 values keep it whole.
    const double clean = 254.0 / 255;
    double pairs = 0;
    for (size_t x = 0; x < data.size(); ++x)
        for (size_t y = x + 1; y < data.size(); ++y)
            pairs += shared[data[x]][data[y]] * weight[x] * weight[y] / (255.0 * 255.0);
    double result = p * p * std::pow(q, static_cast<double>(wire - 2)) * pairs;
    // Three or more damaged bytes, all among the data bytes: a random syndrome, zero with 2^-width.
    double meanWeight = 0;
    for (double w : weight) meanWeight += w / static_cast<double>(weight.size());
    const double width = check_ == proto::FrameCheck::Crc32 ? 48 : 16;
    const size_t n = data.size();
    double choose = static_cast<double>(n) * (n - 1) / 2;  // C(n, 2), advanced to C(n, k) below
    for (size_t k = 3; k <= n; ++k) {
        choose = choose * static_cast<double>(n - k + 1) / static_cast<double>(k);
        const double exactlyK =
            choose * std::pow(p, static_cast<double>(k)) * std::pow(q, static_cast<double>(wire - k));
        result += exactlyK * std::pow(clean * meanWeight, static_cast<double>(k)) * std::pow(2.0, -width);
    }
    worst_ = std::max(worst_, result);
    return result;
}
