// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "plugin_test_support.h"

using namespace crawlerlab;
using crawlerlab::testing::inTreePluginDir;
using crawlerlab::testing::scannedRegistry;
using crawlerlab::testing::testPluginDir;

namespace {
// The python agent plugin is built when CRAWLERLAB_PYTHON is on (the default); the other in-tree plugins always.
#ifdef CRAWLERLAB_WITH_PYTHON_AGENT
const QStringList kInTreeAgents = {"nnapprox", "python", "qlearning", "valueiteration"};
#else
const QStringList kInTreeAgents = {"nnapprox", "qlearning", "valueiteration"};
#endif
// The agents and the four environments: crawler, crawler-table, gridworld, serial-crawler.
const qsizetype kInTreePlugins = kInTreeAgents.size() + 4;

// The record of the test plugin built from `target` (e.g. "crawlerlab_test_throwing").
PluginRecord recordOf(const PluginRegistry& registry, const QString& target) {
    for (const PluginRecord& r : registry.records())
        if (QFileInfo(r.file).fileName().contains(target)) return r;
    ADD_FAILURE() << "no record for " << target.toStdString();
    return {};
}

class BrokenPlugins : public ::testing::Test {
protected:
    void SetUp() override { registry = scannedRegistry({inTreePluginDir(), testPluginDir()}); }
    std::unique_ptr<PluginRegistry> registry;
};
}  // namespace

TEST(PluginRegistry, LoadsEveryInTreePlugin) {
    const auto registry = scannedRegistry({inTreePluginDir()});
    EXPECT_EQ(registry->agentIds(), kInTreeAgents);
    EXPECT_EQ(registry->environmentIds(), QStringList({"crawler", "crawler-table", "gridworld", "serial-crawler"}));
    ASSERT_EQ(registry->records().size(), kInTreePlugins);
    for (const PluginRecord& r : registry->records()) {
        EXPECT_TRUE(r.loaded()) << r.file.toStdString() << ": " << r.reason.toStdString();
        EXPECT_TRUE(r.reason.isEmpty());
        EXPECT_EQ(r.version, "1.0.0");
        EXPECT_TRUE(QFileInfo(r.file).isAbsolute());
    }
    EXPECT_EQ(registry->environmentPlugin("gridworld")->name(), "Grid world");
    EXPECT_EQ(registry->agentPlugin("gridworld"), nullptr);
    EXPECT_EQ(registry->agentPlugin("valueiteration")->parameters().size(), 15)
        << "gamma, epsilon, mode, sweep, theta, exploration, tie_break, epsilon_decay, epsilon_min, temperature, "
           "counter_bonus, range_bonus, range_optimism, vdbe_sigma, initial_reward";
}

TEST(PluginRegistry, FindsPluginsThroughThePathVariable) {
    qputenv("CRAWLERLAB_PLUGIN_PATH", (QStringLiteral("/nonexistent/folder:") + inTreePluginDir()).toUtf8());
    const QStringList paths = PluginRegistry::defaultSearchPaths();
    qunsetenv("CRAWLERLAB_PLUGIN_PATH");
    ASSERT_GE(paths.size(), 2);
    EXPECT_EQ(paths.mid(paths.size() - 2), QStringList({"/nonexistent/folder", inTreePluginDir()}));

    PluginRegistry registry;
    registry.setSearchPaths(paths);
    registry.scan();
    EXPECT_NE(registry.agentPlugin("qlearning"), nullptr);
}

TEST(PluginRegistry, ScanningAgainAddsNothingTwice) {
    const auto registry = scannedRegistry({inTreePluginDir(), inTreePluginDir()});
    registry->scan();
    EXPECT_EQ(registry->records().size(), kInTreePlugins);
}

TEST_F(BrokenPlugins, AFileThatIsNotAPluginIsReportedAsSuch) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_not_a_plugin");
    EXPECT_EQ(r.status, "failed");
    EXPECT_TRUE(r.reason.startsWith("not a Qt plugin")) << r.reason.toStdString();
}

TEST_F(BrokenPlugins, AWrongIidIsReportedWithTheIidFound) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_wrong_iid");
    EXPECT_EQ(r.status, "failed");
    EXPECT_TRUE(r.reason.startsWith("wrong IID 'org.example.SomethingElse/1.0'")) << r.reason.toStdString();
    EXPECT_EQ(registry->agentPlugin("test-wrong-iid"), nullptr);
}

TEST_F(BrokenPlugins, AnApiVersionMismatchIsReportedWithBothVersions) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_api_mismatch");
    EXPECT_EQ(r.status, "failed");
    EXPECT_EQ(r.reason, "API version mismatch: plugin has 99, CrawlerLab has 1");
    EXPECT_EQ(r.id, "test-api-99");  // read from the metadata, without loading the plugin
}

TEST_F(BrokenPlugins, AFactoryReturningNullIsReported) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_null_factory");
    EXPECT_EQ(r.status, "failed");
    EXPECT_EQ(r.reason, "create() returned null");
    EXPECT_EQ(registry->agentPlugin("test-null-factory"), nullptr);
}

TEST_F(BrokenPlugins, AThrowingFactoryIsCaughtAndReported) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_throwing");
    EXPECT_EQ(r.status, "failed");
    EXPECT_EQ(r.reason, "create() threw: deliberately broken factory");
}

TEST_F(BrokenPlugins, AMissingSymbolIsReportedWithTheLoadersError) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_missing_symbol");
    EXPECT_EQ(r.status, "failed");
    EXPECT_TRUE(r.reason.startsWith("cannot load: ")) << r.reason.toStdString();
    EXPECT_TRUE(r.reason.contains("crawlerlabSymbolThatDoesNotExist")) << r.reason.toStdString();
}

TEST_F(BrokenPlugins, ADuplicateIdLosesToThePluginFoundFirst) {
    const PluginRecord r = recordOf(*registry, "crawlerlab_test_duplicate_id");
    EXPECT_EQ(r.status, "failed");
    EXPECT_TRUE(r.reason.startsWith("duplicate id 'qlearning', already loaded from " + inTreePluginDir()))
        << r.reason.toStdString();
    EXPECT_EQ(registry->agentPlugin("qlearning")->name(), "Q-learning / SARSA");
}

TEST_F(BrokenPlugins, TheGoodPluginsStillLoad) {
    EXPECT_EQ(registry->agentIds(), kInTreeAgents + QStringList({"test-faulty", "test-good"}));
    EXPECT_EQ(registry->environmentIds(),
              QStringList({"crawler", "crawler-table", "gridworld", "serial-crawler", "test-faulty-environment"}));
    EXPECT_TRUE(recordOf(*registry, "crawlerlab_test_good").loaded());
    EXPECT_TRUE(recordOf(*registry, "crawlerlab_test_faulty").loaded());
    EXPECT_TRUE(recordOf(*registry, "crawlerlab_test_faulty_environment").loaded());
    // The in-tree plugins and the test folder's 10: every file is listed, loaded or not.
    EXPECT_EQ(registry->records().size(), kInTreePlugins + 10);
    int failed = 0;
    for (const PluginRecord& r : registry->records()) failed += r.loaded() ? 0 : 1;
    EXPECT_EQ(failed, 7);
}

TEST(PluginRegistry, FindsThePluginsNextToTheExecutable) {
    // The test binary is in bin/ like crawlerlab-cli, and the in-tree plugins in bin/plugins.
    int argc = 1;
    char name[] = "plugin_tests";
    char* argv[] = {name, nullptr};
    const QCoreApplication app(argc, argv);
    const QStringList paths = PluginRegistry::defaultSearchPaths();
    const QString appDir = QCoreApplication::applicationDirPath();
    ASSERT_GE(paths.size(), 3);
    EXPECT_EQ(paths.mid(0, 3),
              QStringList({appDir, appDir + "/plugins", QDir::cleanPath(appDir + "/" CRAWLERLAB_TEST_INSTALLED_PLUGINDIR)}));
    PluginRegistry registry;
    registry.scan();
    EXPECT_NE(registry.agentPlugin("valueiteration"), nullptr);
    EXPECT_NE(registry.environmentPlugin("gridworld"), nullptr);
}
