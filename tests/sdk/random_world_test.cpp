// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The random worlds a grader tests on: the same seed gives the same world (a failure's seed finds it again), the
// spec's counts are what is drawn, and every world is one the planner and the world files accept.
#include "sdk/random_world.h"

#include <gtest/gtest.h>

#include <set>

#include "sdk/world_file.h"

namespace crawlerlab {
namespace {

int countOf(const World& w, core::CellKind kind) {
    int n = 0;
    for (core::CellKind k : w.cells) n += k == kind;
    return n;
}

RandomWorldSpec spec(uint32_t seed) {
    RandomWorldSpec s;
    s.seed = seed;
    s.rows = 6;
    s.cols = 7;
    s.slip = 0.2f;
    s.walls = 5;
    s.terminals = 2;
    s.cliffs = 3;
    return s;
}

TEST(RandomWorld, TheSameSeedGivesTheSameWorld) {
    for (uint32_t seed : {0u, 1u, 17u, 4294967295u}) EXPECT_TRUE(randomWorld(spec(seed)) == randomWorld(spec(seed)));
}

TEST(RandomWorld, SeedsGiveDifferentLayouts) {
    std::set<std::vector<core::CellKind>> layouts;
    for (uint32_t seed = 1; seed <= 20; ++seed) layouts.insert(randomWorld(spec(seed)).cells);
    EXPECT_GE(layouts.size(), 19u);  // 42 cells, 11 special: two equal layouts in twenty are all but impossible
}

TEST(RandomWorld, HoldsWhatTheSpecAsksForAndValidates) {
    for (uint32_t seed = 1; seed <= 50; ++seed) {
        const World w = randomWorld(spec(seed));
        EXPECT_EQ(w.rows, 6);
        EXPECT_EQ(w.cols, 7);
        EXPECT_EQ(countOf(w, core::CellKind::Wall), 5);
        EXPECT_EQ(countOf(w, core::CellKind::Terminal), 2);
        EXPECT_EQ(countOf(w, core::CellKind::Cliff), 3);
        EXPECT_EQ(countOf(w, core::CellKind::Start), 1);
        EXPECT_EQ(w.cells[static_cast<size_t>(w.start)], core::CellKind::Start);
        EXPECT_FLOAT_EQ(w.slip, 0.2f);
        EXPECT_EQ(core::validateWorld(w.view()), core::WorldError::None) << seed;
        // A world file of it reads back as the same world, so a teacher can save and share it.
        QString error;
        const std::optional<World> back = parseWorld(worldToJson(w), QStringLiteral("random"), &error);
        ASSERT_TRUE(back.has_value()) << error.toStdString();
        EXPECT_TRUE(*back == w) << seed;
    }
}

TEST(RandomWorld, ProblemsNameWhatIsWrong) {
    RandomWorldSpec s = spec(1);
    EXPECT_TRUE(randomWorldProblem(s).isEmpty());
    s.rows = 0;
    EXPECT_TRUE(randomWorldProblem(s).contains(QStringLiteral("0x7")));
    s = spec(1);
    s.walls = 40;  // 40 + 2 + 3 > 41 cells beside the start
    EXPECT_TRUE(randomWorldProblem(s).contains(QStringLiteral("do not fit")));
    s.walls = 36;  // exactly fills the grid
    EXPECT_TRUE(randomWorldProblem(s).isEmpty());
    s.slip = 1.5f;
    EXPECT_TRUE(randomWorldProblem(s).contains(QStringLiteral("slip")));
    s = spec(1);
    s.cliffs = -1;
    EXPECT_FALSE(randomWorldProblem(s).isEmpty());
}

}  // namespace
}  // namespace crawlerlab
