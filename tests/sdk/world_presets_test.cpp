// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The shipped presets: all of them load from the library's resources, pass
// core's validation, and hold the cells the books draw.
#include <QDir>

#include "world_test_support.h"

namespace crawlerlab {
namespace {

using testing::preset;

TEST(WorldPresets, TheNineClassicPresetsAreShipped) {
    const QStringList expected = {"aima-4x3", "cliff",      "flat",       "frozenlake-4x4", "frozenlake-8x8",
                                  "rough",    "sutton-3.5", "sutton-4.1", "windy"};
    for (const QString& name : expected) EXPECT_TRUE(presetNames().contains(name)) << name.toStdString();
}

TEST(WorldPresets, EveryPresetLoadsAndValidates) {
    for (const QString& name : presetNames()) {
        QString error;
        const std::optional<World> w = loadWorld(QStringLiteral("preset:") + name, &error);
        ASSERT_TRUE(w.has_value()) << error.toStdString();
        EXPECT_TRUE(error.isEmpty());
        EXPECT_EQ(core::validateWorld(w->view()), core::WorldError::None) << name.toStdString();
        EXPECT_FALSE(w->name.isEmpty()) << name.toStdString();
        EXPECT_FALSE(w->description.isEmpty()) << name.toStdString();
    }
}

TEST(WorldPresets, PresetFilesInTheSourceTreeEqualTheEmbeddedOnes) {
    const QDir dir(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/worlds"));
    const QStringList files = dir.entryList({QStringLiteral("*.world.json")}, QDir::Files, QDir::Name);
    EXPECT_EQ(files.size(), presetNames().size()) << "reconfigure cmake after adding a preset";
    for (const QString& file : files) {
        QString error;
        const std::optional<World> w = loadWorld(dir.filePath(file), &error);
        ASSERT_TRUE(w.has_value()) << error.toStdString();
        const QString name = file.left(file.size() - 11);
        EXPECT_TRUE(*w == preset(name.toUtf8().constData())) << file.toStdString();
    }
}

TEST(WorldPresets, FlatPaysOnlyForMovingTheArmOnTheGround) {
    const World w = preset("flat");
    EXPECT_EQ(w.edges, core::EdgeRule::Block);
    EXPECT_EQ(w.start, 0);
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c) {
            EXPECT_EQ(w.reward(r, c, core::Left), r >= 2 && c >= 1 ? 1 : 0) << r << "," << c;
            EXPECT_EQ(w.reward(r, c, core::Right), r >= 2 && c <= 3 ? -1 : 0) << r << "," << c;
            EXPECT_EQ(w.reward(r, c, core::Up), 0);
            EXPECT_EQ(w.reward(r, c, core::Down), 0);
        }
}

TEST(WorldPresets, RoughDoublesTheLowestRow) {
    const World flat = preset("flat"), rough = preset("rough");
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c)
            for (int a = 0; a < core::kActionCount; ++a)
                EXPECT_EQ(rough.reward(r, c, a), (r == 4 ? 2 : 1) * flat.reward(r, c, a));
}

TEST(WorldPresets, CliffSendsAFallBackToTheStartForMinusOneHundred) {
    const World w = preset("cliff");
    const core::Outcome fall = core::intendedOutcome(w.view(), w.stateAt(3, 0), core::Right);
    EXPECT_EQ(fall.next, w.stateAt(3, 0));
    EXPECT_EQ(fall.reward, -100);
    EXPECT_EQ(w.start, w.stateAt(3, 0));
    EXPECT_EQ(w.cells[static_cast<size_t>(w.stateAt(3, 11))], core::CellKind::Terminal);
}

TEST(WorldPresets, FrozenLakeSlipsToEachSideAsOftenAsItGoesStraight) {
    const World w = preset("frozenlake-4x4");
    core::Outcome out[core::kMaxOutcomes];
    ASSERT_EQ(core::transitionOutcomes(w.view(), w.stateAt(1, 2), core::Down, out), 3);
    for (const core::Outcome& o : out) EXPECT_NEAR(o.probability, 1.0 / 3.0, 1e-6);
}

}  // namespace
}  // namespace crawlerlab
