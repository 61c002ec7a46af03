// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The crawler plugins: the kinematic crawler's model is its joint grid with the expected reward of each
// move, so planners find the gait of each surface; the reward-table crawler serves the paper's presets.
#include <QTemporaryDir>
#include <cmath>

#include "core/grid_world.h"
#include "crawler_test_support.h"
#include "sdk/planning.h"
#include "sdk/world_file.h"

using namespace crawlerlab;
using namespace crawlerlab::core;
using crawlerlab::testing::crawlerRegistry;
using crawlerlab::testing::kinematicCrawler;

namespace {
CycleReport gaitOn(PluginRegistry& registry, const QString& surface) {
    std::unique_ptr<Environment> crawler = kinematicCrawler(registry, surface);
    if (!crawler) return {};
    PlannerOptions options;
    options.gamma = 0.9f;
    return planWorld(*crawler->model(), options).cycle;
}
}  // namespace

TEST(CrawlerPlugin, BothCrawlersAreRegistered) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    EXPECT_TRUE(registry->environmentIds().contains("crawler"));
    EXPECT_TRUE(registry->environmentIds().contains("crawler-table"));
}

TEST(CrawlerPlugin, TheCs188ModelHas117StatesAnd424StateActionPairs) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    std::unique_ptr<Environment> crawler = kinematicCrawler(*registry, "cs188");
    ASSERT_NE(crawler, nullptr);
    const World& model = *crawler->model();
    EXPECT_EQ(model.stateCount(), 117);
    EXPECT_EQ(model.start, 4 * 13 + 6);
    int pairs = 0;
    Value largest = 0;
    for (StateId s = 0; s < model.stateCount(); ++s) {
        EXPECT_EQ(availableActions(model.view(), s), crawler->availableActions(s)) << "state " << s;
        pairs += actionCount(crawler->availableActions(s));
        for (int a = 0; a < kActionCount; ++a) largest = std::max(largest, std::fabs(model.rewards[s * 4 + a]));
    }
    EXPECT_EQ(pairs, 424);
    EXPECT_NEAR(largest, 8.709f, 1e-3f);
}

TEST(CrawlerPlugin, TheModelsMovesAndRewardsAreWhatTheCrawlerDoes) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    for (const char* surface : {"carpet", "table", "snow", "cs188"}) {
        std::unique_ptr<Environment> crawler = kinematicCrawler(*registry, surface);
        ASSERT_NE(crawler, nullptr);
        const World& model = *crawler->model();
        for (StateId s = 0; s < model.stateCount(); ++s) {
            for (int a = 0; a < kActionCount; ++a) {
                const Outcome planned = intendedOutcome(model.view(), s, a);
                const StepResult taken = crawler->step(s, a);
                ASSERT_EQ(planned.next, taken.next) << surface << " state " << s << " action " << a;
                // No noise by default, so the expected reward is the reward.
                if (taken.next != kNoState) {
                    EXPECT_NEAR(planned.reward, taken.reward, 1e-4f) << surface;
                }
            }
        }
    }
}

TEST(CrawlerPlugin, ValueIterationFindsADifferentGaitOnCarpetTableAndSnow) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    const CycleReport carpet = gaitOn(*registry, "carpet");
    const CycleReport table = gaitOn(*registry, "table");
    const CycleReport snow = gaitOn(*registry, "snow");
    for (const CycleReport* gait : {&carpet, &table, &snow}) {
        ASSERT_TRUE(gait->cycle.found);
        EXPECT_GT(gait->cycle.averageReward, 0);
    }
    EXPECT_NE(carpet.states, table.states);
    EXPECT_NE(carpet.states, snow.states);
    EXPECT_NE(table.states, snow.states);
    EXPECT_EQ(carpet.cycle.length, 10);
    EXPECT_EQ(table.cycle.length, 8);
    EXPECT_EQ(snow.cycle.length, 20);
}

TEST(CrawlerPlugin, EncoderNoiseIsSeededAndAveragesToTheModelsReward) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    QString error;
    const ParameterSet noisy = {{"surface", "cs188"}, {"noise", 2.0}};
    std::unique_ptr<Environment> a = registry->environmentPlugin("crawler")->create(noisy, &error);
    std::unique_ptr<Environment> b = registry->environmentPlugin("crawler")->create(noisy, &error);
    ASSERT_NE(a, nullptr) << error.toStdString();
    a->seed(7);
    b->seed(7);
    const StateId s = a->reset();
    const int action = Up;
    double sum = 0;
    for (int i = 0; i < 4000; ++i) {
        const StepResult ra = a->step(s, action), rb = b->step(s, action);
        ASSERT_EQ(ra.reward, rb.reward);
        sum += ra.reward;
    }
    EXPECT_NEAR(sum / 4000, a->model()->rewards[s * 4 + action], 0.15);
}

TEST(CrawlerPlugin, TheAnimationContinuesEachMoveWhereTheNextOneStarts) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    std::unique_ptr<Environment> crawler = kinematicCrawler(*registry, "snow");
    const EnvironmentAnimation* animation = crawler->animation();
    ASSERT_NE(animation, nullptr);
    const StateId s = crawler->reset();
    const CrawlerScene end = animation->scene(s, Up, 10, 1);
    const StateId next = crawler->step(s, Up).next;
    const CrawlerScene start = animation->scene(next, -1, 10 + animation->displacement(s, Up), 0);
    EXPECT_NEAR(end.pose.tip.x, start.pose.tip.x, 1e-3);
    EXPECT_NEAR(end.pose.tip.z, start.pose.tip.z, 1e-3);
    EXPECT_EQ(end.surface, SurfaceKind::Snow);
    EXPECT_FLOAT_EQ(end.groundZ(), -12);
}

TEST(CrawlerPlugin, TheRewardTableCrawlerServesThePapersPresetsAndWorldFiles) {
    std::unique_ptr<PluginRegistry> registry = crawlerRegistry();
    EnvironmentPlugin* table = registry->environmentPlugin("crawler-table");
    ASSERT_NE(table, nullptr);
    QString error;
    for (const char* preset : {"flat", "rough"}) {
        std::unique_ptr<Environment> crawler = table->create({{"table", preset}}, &error);
        ASSERT_NE(crawler, nullptr) << error.toStdString();
        EXPECT_EQ(*crawler->model(), *loadWorld(QString("preset:%1").arg(preset), &error));
        // Drawn in the robot view as the paper's GUI animates it (the pose from the grid state).
        EXPECT_NE(crawler->animation(), nullptr);
    }

    // A tabulated surface, saved as a world file, loads back as the same reward table.
    std::unique_ptr<Environment> snow = kinematicCrawler(*registry, "snow");
    QTemporaryDir dir;
    const QString file = dir.filePath("snow.world.json");
    ASSERT_TRUE(saveWorld(*snow->model(), file, &error)) << error.toStdString();
    std::unique_ptr<Environment> fromFile = table->create({{"table", file}}, &error);
    ASSERT_NE(fromFile, nullptr) << error.toStdString();
    EXPECT_EQ(*fromFile->model(), *snow->model());
}
