// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A table write from the host, never half-applied (docs/protocol.md,
// "Tables"): chunks are staged in the EEPROM, not in RAM (a 10x10 R table
// is 800 bytes of the 2 KB), checked in order against the announced count
// and CRC, and copied into the learner only at the commit.
#include "firmware/app/learner.h"

namespace crawlerlab {
namespace firmware {

/** What a Begin, Chunk or Commit did: Ok, or the NAK to answer with. */
struct WriteResult {
    bool ok;
    core::protocol::ErrorCode code;
    uint16_t detail;
};

class TableWriter {
public:
    TableWriter() : active_(false) {}

    WriteResult begin(const Learner& learner, const core::protocol::TableBegin& begin);
    WriteResult chunk(const core::protocol::TableChunk& chunk);
    WriteResult commit(Learner& learner, uint8_t table);

    bool active() const { return active_; }

    /**
     * Where the staged elements live. When the saved table and the staging area do not both fit in 1 KB
     * (grids above 7x7), staging reuses the save area and a Begin invalidates the saved copy.
     */
    static uint16_t stagingAddress();

private:
    uint16_t crc_, expectedCrc_, next_, end_;
    uint8_t table_;
    bool active_;
};

}  // namespace firmware
}  // namespace crawlerlab
