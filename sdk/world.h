// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A grid world with its own storage: what a world file holds, and the view
// of it that core/ algorithms take.
#include <QString>
#include <vector>

#include "core/grid_world.h"
#include "sdk/sdk_export.h"

namespace crawlerlab {

class CRAWLERLAB_SDK_EXPORT World {
public:
    QString name;
    QString description;
    int rows = 0;
    int cols = 0;
    std::vector<core::CellKind> cells;  ///< rows*cols
    std::vector<core::Value> rewards;   ///< rows*cols*4, R(s,a) at [s*4 + a]
    std::vector<core::Value> arrive;    ///< empty, or rows*cols
    std::vector<core::Jump> jumps;
    std::vector<int8_t> wind;  ///< empty, or cols
    core::Value slip = 0;
    core::EdgeRule edges = core::EdgeRule::Block;
    core::StateId start = 0;

    /** An all-free rows x cols world, rewards 0, start (0, 0). */
    static World blank(int rows, int cols);

    /** The view core/ works on; valid while this World is alive and unchanged in size. */
    core::GridWorld view() const;

    int stateCount() const { return rows * cols; }

    /** Whether an episode can end anywhere: a terminal cell, or a dead end (a cell with no action). */
    bool endsEpisodes() const;
    core::StateId stateAt(int row, int col) const { return row * cols + col; }
    core::Value& reward(int row, int col, int action) { return rewards[(row * cols + col) * core::kActionCount + action]; }
    core::Value reward(int row, int col, int action) const {
        return rewards[(row * cols + col) * core::kActionCount + action];
    }

    bool operator==(const World& other) const;
    bool operator!=(const World& other) const { return !(*this == other); }
};

}  // namespace crawlerlab
