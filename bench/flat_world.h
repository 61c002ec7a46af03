// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The paper's "flat" crawler world (Figure 9) scaled to any size, built in
// code so that the benchmarks need no files: every cell free, edges block,
// no slip, jumps, wind or arrival rewards. That is exactly the shape that
// core::sweep() sends down its plain deterministic fast path.
#include <cstddef>
#include <vector>

#include "core/grid_world.h"

namespace crawlerlab {
namespace bench {

class FlatWorld {
public:
    FlatWorld(int rows, int cols)
        : cells_(static_cast<size_t>(rows) * cols, core::CellKind::Free),
          rewards_(static_cast<size_t>(rows) * cols * core::kActionCount, 0.0f) {
        // Pulling the arm left while it touches the ground (the lower 3/5 of
        // the vertical joint's range) moves the crawler forward, right moves it
        // back: the reward pattern of the paper's flat surface.
        const int ground = rows - (rows * 3 + 4) / 5;
        for (int r = ground; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                const size_t s = static_cast<size_t>(r) * cols + c;
                rewards_[s * core::kActionCount + core::Left] = 1.0f;
                rewards_[s * core::kActionCount + core::Right] = -1.0f;
            }
        world_.rows = rows;
        world_.cols = cols;
        world_.cells = cells_.data();
        world_.rewards = rewards_.data();
        world_.arrive = nullptr;
        world_.jumps = nullptr;
        world_.jumpCount = 0;
        world_.wind = nullptr;
        world_.slip = 0;
        world_.edges = core::EdgeRule::Block;
        world_.start = 0;
    }

    const core::GridWorld& world() const { return world_; }
    core::StateId states() const { return core::stateCount(world_); }

private:
    std::vector<core::CellKind> cells_;
    std::vector<core::Value> rewards_;
    core::GridWorld world_;
};

/**
 * The bytes one optimal sweep has to move per cell, the accounting every
 * bandwidth ratio uses: the cell kind (1 B), the four rewards (16 B), the
 * state's value read (4 B) and written (4 B). Neighbour reads hit the cache
 * lines the row before and after already brought in, so they are not counted.
 */
const size_t kSweepBytesPerCell = 1 + 4 * sizeof(core::Value) + sizeof(core::Value) + sizeof(core::Value);

}  // namespace bench
}  // namespace crawlerlab
