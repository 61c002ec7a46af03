// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The paper's reward-table crawler with a body to draw: a grid world over its reward table R(s,a) whose robot
// view shows the crawler as the paper's GUI animates it, in x-z projection. The pose comes from the grid state,
// the row the arm's joint (row 0 up, the last row down on the ground) and the column the hand's (column 0
// swung back, the last column forward), through core's crawler kinematics; the body advances by the reward
// the table pays for the move, not by the kinematics, so the picture always tells what the table says.
#include <mutex>
#include <vector>

#include "core/crawler_kinematics.h"
#include "sdk/gridworld/grid_world_environment.h"

namespace crawlerlab {

/** The joints of a rows x cols reward table drawn as the crawler: the tip touches the ground from the third row. */
core::CrawlerConfig tableCrawlerConfig(int rows, int cols);

/** How far the body moves for one unit of reward, in the painter's units: about one hand stroke of a column. */
constexpr double kTableCrawlerLengthPerReward = 12.0;

class TableCrawlerEnvironment : public GridWorldEnvironment, public EnvironmentAnimation {
public:
    explicit TableCrawlerEnvironment(World world);

    const EnvironmentAnimation* animation() const override { return this; }
    bool replaceModel(const World& world, QString* error) override;

    CrawlerScene scene(core::StateId state, int action, double bodyX, double t) const override;
    /** The reward the table pays for the move, times kTableCrawlerLengthPerReward; 0 where there is no move. */
    double displacement(core::StateId state, int action) const override;

private:
    core::StateId neighbour(core::StateId state, int action) const;

    const core::CrawlerConfig config_;
    // The views ask from the GUI thread while the runner may take an edited table: a copy under a lock.
    mutable std::mutex rewardsMutex_;
    std::vector<core::Value> moveRewards_;  ///< R(s,a) plus the arrival reward of the cell it leads to
};

}  // namespace crawlerlab
