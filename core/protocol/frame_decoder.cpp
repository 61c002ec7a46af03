// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/frame_decoder.h"

namespace crawlerlab {
namespace core {
namespace protocol {

FrameDecoder::FrameDecoder(uint8_t* buffer, size_t capacity) : buffer_(buffer), capacity_(capacity) {
    frame_ = FrameView{FrameHeader{0, 0, 0}, buffer, 0, 0};
    lastError_ = Status::Ok;
    resetCounters();
    reset();
}

void FrameDecoder::resetCounters() { counters_ = LinkCounters{0, 0, 0, 0, 0, 0, 0}; }

void FrameDecoder::reset() {
    size_ = 0;
    blockLeft_ = 0;
    zeroPending_ = false;
    started_ = false;
    overflow_ = false;
}

bool FrameDecoder::push(uint8_t byte) {
    if (byte == 0) return endOfFrame();
    if (overflow_) return false;
    if (blockLeft_ == 0) {
        // A code byte: the previous block's implicit zero is real now that another block follows.
        if (zeroPending_) {
            if (size_ >= capacity_ || size_ >= kMaxBodySize) {
                overflow_ = true;
                return false;
            }
            buffer_[size_++] = 0;
        }
        started_ = true;
        blockLeft_ = static_cast<uint8_t>(byte - 1);
        zeroPending_ = byte != 0xFF;
        return false;
    }
    if (size_ >= capacity_ || size_ >= kMaxBodySize) {
        overflow_ = true;
        return false;
    }
    buffer_[size_++] = byte;
    --blockLeft_;
    return false;
}

bool FrameDecoder::endOfFrame() {
    const bool started = started_;
    const bool overflow = overflow_;
    const bool truncated = blockLeft_ != 0;
    const size_t size = size_;
    reset();
    // Back-to-back delimiters (the sender's leading 0x00 after a trailing one) are not frames.
    if (!started) return false;
    if (overflow) {
        lastError_ = Status::TooLong;
        ++counters_.tooLong;
        return false;
    }
    if (truncated) {
        lastError_ = Status::BadCobs;
        ++counters_.badCobs;
        return false;
    }
    FrameView view;
    lastError_ = checkFrameBody(buffer_, size, view, check_);
    switch (lastError_) {
    case Status::Ok:
        frame_ = view;
        ++counters_.framesGood;
        return true;
    case Status::TooShort: ++counters_.tooShort; break;
    case Status::TooLong: ++counters_.tooLong; break;
    case Status::BadCrc: ++counters_.badCrc; break;
    case Status::BadLength: ++counters_.badLength; break;
    default: ++counters_.badHeader; break;
    }
    return false;
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab
