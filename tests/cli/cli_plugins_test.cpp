// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <QJsonArray>

#include "cli_runner.h"

using crawlerlab::testing::runCli;

namespace {
QJsonObject recordOf(const QJsonObject& listing, const QString& fileEnd) {
    for (const QJsonValue& v : listing["plugins"].toArray())
        if (v.toObject()["file"].toString().endsWith(fileEnd)) return v.toObject();
    return {};
}
const QString kTestPlugins = QStringLiteral("CRAWLERLAB_PLUGIN_PATH=" CRAWLERLAB_TEST_PLUGIN_DIR);
}  // namespace

TEST(CliPlugins, ListsTheInTreePluginsWithIdKindVersionFileAndStatus) {
    const auto r = runCli({"plugins", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject vi = recordOf(r.json(), "libcrawlerlab_valueiteration.so");
    EXPECT_EQ(vi["id"].toString(), "valueiteration");
    EXPECT_EQ(vi["kind"].toString(), "agent");
    EXPECT_EQ(vi["status"].toString(), "loaded");
    EXPECT_FALSE(vi["version"].toString().isEmpty());
    EXPECT_EQ(recordOf(r.json(), "libcrawlerlab_gridworld.so")["kind"].toString(), "environment");
}

TEST(CliPlugins, ReportsBrokenPluginsWithTheirReasonAndKeepsTheGoodOnes) {
    const auto r = runCli({"plugins", "--json"}, {kTestPlugins});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const struct {
        const char* file;
        const char* reason;
    } broken[] = {
        {"libcrawlerlab_test_not_a_plugin.so", "not a"},
        {"libcrawlerlab_test_wrong_iid.so", "IID"},
        {"libcrawlerlab_test_api_mismatch.so", "API version mismatch"},
        {"libcrawlerlab_test_null_factory.so", "null"},
    };
    for (const auto& b : broken) {
        const QJsonObject rec = recordOf(r.json(), b.file);
        EXPECT_EQ(rec["status"].toString(), "failed") << b.file;
        EXPECT_TRUE(rec["reason"].toString().contains(b.reason, Qt::CaseInsensitive))
            << b.file << ": " << rec["reason"].toString().toStdString();
    }
    EXPECT_EQ(recordOf(r.json(), "libcrawlerlab_test_good.so")["status"].toString(), "loaded");
    EXPECT_EQ(recordOf(r.json(), "libcrawlerlab_qlearning.so")["status"].toString(), "loaded");
}

// A plugin that is there but did not load is named with its file and reason (it was "unknown algorithm", which
// hid why), and it is a run-time failure, not a usage error.
TEST(CliPlugins, AnAlgorithmWhosePluginDidNotLoadIsNamedWithItsReason) {
    const auto r =
        runCli({"learn", "preset:flat", "--algorithm", "test-null-factory", "--steps", "10"}, {kTestPlugins});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("the plugin \"test-null-factory\" did not load: ")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("libcrawlerlab_test_null_factory.so: ")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("null", Qt::CaseInsensitive)) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains("unknown algorithm")) << r.err.toStdString();
}

TEST(CliPlugins, TheTextListingShowsEachFailureReason) {
    const auto r = runCli({"plugins"}, {kTestPlugins});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains("API version mismatch")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains("valueiteration"));
}

TEST(CliLearn, APluginFileCanBeGivenAsTheAlgorithm) {
    const auto r = runCli({"learn", "preset:flat", "--algorithm",
                           QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/plugins/libcrawlerlab_qlearning.so"), "--steps",
                           "200", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["steps"].toInt(), 200);
}

TEST(CliLearn, AnOptionTheAlgorithmDoesNotHaveIsAnError) {
    const auto r = runCli({"learn", "preset:flat", "--algorithm", "valueiteration", "--alpha", "0.3"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("has no parameter alpha")) << r.err.toStdString();
}

TEST(CliLearn, SetPassesAnyParameterToThePlugin) {
    const auto bad = runCli({"learn", "preset:flat", "--algorithm", "qlearning", "--set", "variant=expected"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.err.contains("variant")) << bad.err.toStdString();
    const auto good = runCli(
        {"learn", "preset:cliff", "--algorithm", "qlearning", "--set", "variant=sarsa", "--episodes", "20", "--json"});
    EXPECT_EQ(good.exitCode, 0) << good.err.toStdString();
}
