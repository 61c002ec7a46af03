// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "table_crawler_environment.h"

namespace crawlerlab {

namespace {
// CS188's body and links; the arm from 0.4 rad (up) to -0.8 rad (down), the hand from -2.2 rad (swung back under
// the arm) to -0.95 rad (forward), measured from the body. With these, on the paper's 5 x 5 tables the tip is in
// the air in rows 0 and 1 and on the ground in rows 2 to 4, the rows where flat and rough pay (Figures 9, 10).
const core::Value kArmUp = 0.4f, kArmDown = -0.8f;
const core::Value kHandBack = -2.2f, kHandForward = -0.95f;

std::vector<core::Value> moveRewardsOf(const World& world) {
    std::vector<core::Value> rewards(world.rewards.begin(), world.rewards.end());
    if (world.arrive.empty()) return rewards;
    for (core::StateId s = 0; s < world.stateCount(); ++s) {
        for (int a = 0; a < core::kActionCount; ++a) {
            const int row = s / world.cols + core::actionRowDelta(a), col = s % world.cols + core::actionColDelta(a);
            if (row >= 0 && row < world.rows && col >= 0 && col < world.cols)
                rewards[static_cast<size_t>(s) * core::kActionCount + a] += world.arrive[row * world.cols + col];
        }
    }
    return rewards;
}
}  // namespace

core::CrawlerConfig tableCrawlerConfig(int rows, int cols) {
    core::CrawlerConfig c = core::cs188Crawler();
    c.geometry.rows = rows;
    c.geometry.cols = cols;
    // A reversed range flips the grid: row 0 is the highest arm, as in the paper's tables.
    c.geometry.armMin = kArmUp;
    c.geometry.armMax = kArmDown;
    c.geometry.handMin = kHandBack;
    c.geometry.handMax = kHandForward;
    c.start = 0;
    return c;
}

TableCrawlerEnvironment::TableCrawlerEnvironment(World world)
    : GridWorldEnvironment(world),
      config_(tableCrawlerConfig(world.rows, world.cols)),
      moveRewards_(moveRewardsOf(world)) {}

bool TableCrawlerEnvironment::replaceModel(const World& world, QString* error) {
    if (!GridWorldEnvironment::replaceModel(world, error)) return false;
    std::lock_guard<std::mutex> lock(rewardsMutex_);
    // Another size starts a new run (a new environment); until then the poses stay those of the first grid.
    if (world.rows == config_.geometry.rows && world.cols == config_.geometry.cols) moveRewards_ = moveRewardsOf(world);
    return true;
}

core::StateId TableCrawlerEnvironment::neighbour(core::StateId state, int action) const {
    const int rows = config_.geometry.rows, cols = config_.geometry.cols;
    if (state < 0 || state >= rows * cols || action < 0 || action >= core::kActionCount) return core::kNoState;
    const int row = state / cols + core::actionRowDelta(action), col = state % cols + core::actionColDelta(action);
    return row >= 0 && row < rows && col >= 0 && col < cols ? row * cols + col : core::kNoState;
}

double TableCrawlerEnvironment::displacement(core::StateId state, int action) const {
    if (neighbour(state, action) == core::kNoState) return 0;
    std::lock_guard<std::mutex> lock(rewardsMutex_);
    const size_t at = static_cast<size_t>(state) * core::kActionCount + action;
    return at < moveRewards_.size() ? moveRewards_[at] * kTableCrawlerLengthPerReward : 0.0;
}

CrawlerScene TableCrawlerEnvironment::scene(core::StateId state, int action, double bodyX, double t) const {
    CrawlerScene scene;
    const core::CrawlerGeometry& g = config_.geometry;
    const core::StateId cells = g.rows * g.cols;
    if (state < 0 || state >= cells) state = 0;
    const core::StateId next = neighbour(state, action);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    core::JointAngles q = core::cellAngles(g, state);
    double x = bodyX;
    if (action >= 0 && next != core::kNoState) {
        q = core::lerpAngles(q, core::cellAngles(g, next), static_cast<core::Value>(t));
        x += displacement(state, action) * t;
    }
    scene.pose = core::crawlerPoseAt(config_, q, static_cast<core::Value>(x));
    scene.surface = core::SurfaceKind::Carpet;
    scene.extent = g.bodyLength + g.armLength + g.handLength;
    scene.bodyHeight = g.bodyHeight;
    scene.distance = x;
    // The counter shows the table's reward units: the distance walked in rewards.
    scene.counts = x / kTableCrawlerLengthPerReward;
    return scene;
}

}  // namespace crawlerlab
