// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/duplicate_filter.h"

namespace crawlerlab {
namespace core {
namespace protocol {

void DuplicateFilter::remember(const FrameView& command, const uint8_t* response, size_t length) {
    if (length == 0 || length > capacity_) {
        forget();
        return;
    }
    for (size_t i = 0; i < length; ++i) cache_[i] = response[i];
    length_ = length;
    seq_ = command.header.seq;
    type_ = command.header.type;
    crc_ = command.crc;
    valid_ = true;
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab
