// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Experiment files are written by hand: every mistake gives one line that names the key.
#include <gtest/gtest.h>

#include <QLocale>

#include "experiment_test_support.h"

namespace crawlerlab {
namespace {

const char* const kGood = R"({
    "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
    "algorithm": {"plugin": "valueiteration", "parameters": {"epsilon": 0.1}},
    "steps": 100, "seeds": 3,
    "sweep": {"parameter": "gamma", "values": [0.5, 0.9]}
})";

// The error of `json` after replacing `from` with `to` in kGood.
QString errorOf(const QString& from, const QString& to) {
    QString text = QString::fromUtf8(kGood);
    EXPECT_TRUE(text.contains(from)) << from.toStdString();
    text.replace(from, to);
    QString error;
    EXPECT_FALSE(parseExperiment(text.toUtf8(), &error, QStringLiteral("x.experiment.json")).has_value());
    return error;
}

TEST(ExperimentSpec, ParsesTheGoodFile) {
    QString error;
    const std::optional<ExperimentSpec> spec = parseExperiment(kGood, &error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->environment, "gridworld");
    EXPECT_EQ(spec->environmentParameters.value("world").toString(), "preset:flat");
    EXPECT_EQ(spec->steps, 100);
    EXPECT_EQ(spec->seeds, (std::vector<uint32_t>{1, 2, 3}));
    EXPECT_EQ(spec->runCount(), 6);
    EXPECT_EQ(spec->valueLabel(1), "0.9");
    EXPECT_DOUBLE_EQ(spec->algorithmParametersFor(1).value("gamma").toDouble(), 0.9);
    EXPECT_DOUBLE_EQ(spec->algorithmParametersFor(1).value("epsilon").toDouble(), 0.1);
    EXPECT_EQ(spec->metrics, kKnownMetrics);
}

// The same seed twice is the same run twice: two samples that are one.
TEST(ExperimentSpec, ASeedListedTwiceIsAnError) {
    EXPECT_EQ(errorOf("\"seeds\": 3", "\"seeds\": [4, 9, 4]"),
              "x.experiment.json: seeds[2]: 4 is listed twice (also seeds[0]): the same seed gives the same run");
}

// A JSON reader keeps the last of two equal keys without a word: refused like an unknown key, wherever it is.
TEST(ExperimentSpec, AKeyGivenTwiceIsAnError) {
    EXPECT_EQ(errorOf("\"steps\": 100,", "\"steps\": 100, \"steps\": 5,"),
              "x.experiment.json: steps: the key appears twice (a key may be given only once)");
    EXPECT_EQ(errorOf("{\"epsilon\": 0.1}", "{\"epsilon\": 0.1, \"epsilon\": 0.3}"),
              "x.experiment.json: algorithm.parameters.epsilon: the key appears twice (a key may be given only once)");
}

TEST(ExperimentSpec, SeedsMayBeAList) {
    QString error;
    const auto spec =
        parseExperiment(QString::fromUtf8(kGood).replace("\"seeds\": 3", "\"seeds\": [7, 11]").toUtf8(), &error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->seeds, (std::vector<uint32_t>{7, 11}));
}

TEST(ExperimentSpec, ErrorsNameTheKey) {
    EXPECT_EQ(errorOf("\"seeds\": 3", "\"seeds\": \"ten\""),
              "x.experiment.json: seeds: expected a positive integer or a list of integers, got \"ten\"");
    EXPECT_EQ(errorOf("\"seeds\": 3", "\"seeds\": [1, -2]"),
              "x.experiment.json: seeds[1]: expected an integer in [0, 4294967295], got -2");
    EXPECT_EQ(errorOf("\"steps\": 100", "\"steps\": 0"),
              "x.experiment.json: steps: expected an integer in [1, 100000000], got 0");
    EXPECT_EQ(errorOf("\"steps\": 100,", "\"stepz\": 100,"),
              "x.experiment.json: stepz: unknown key (expected one of name, description, environment, algorithm, "
              "steps, episodes, episode_step_limit, seeds, sweep, window, cycle_interval, metrics)");
    EXPECT_EQ(errorOf("[0.5, 0.9]", "[]"),
              "x.experiment.json: sweep.values: expected a list of 1 to 1000 values, got a list");
    EXPECT_EQ(errorOf("[0.5, 0.9]", "[0.5, 0.5]"), "x.experiment.json: sweep.values[1]: 0.5 is listed twice");
    EXPECT_EQ(errorOf("\"parameter\": \"gamma\"", "\"parameter\": 3"),
              "x.experiment.json: sweep.parameter: expected a parameter name (gamma, epsilon, alpha, ...), "
              "\"algorithm\", \"environment\" or \"environment.KEY\", got 3");
    EXPECT_EQ(errorOf("\"plugin\": \"gridworld\", ", "\"plugin\": \"gridworld\", \"params\": 1, "),
              "x.experiment.json: environment.params: unknown key (expected one of plugin, parameters)");
    EXPECT_EQ(errorOf("\"steps\": 100,", "\"steps\": 100, \"episodes\": 5,"),
              "x.experiment.json: episodes: give \"steps\" or \"episodes\", not both");
    EXPECT_EQ(errorOf("\"steps\": 100,", ""), "x.experiment.json: steps: missing (give \"steps\" or \"episodes\")");
    EXPECT_TRUE(errorOf("}\n}", "}").startsWith("x.experiment.json: not JSON ("));
}

TEST(ExperimentSpec, PluginErrorsNameTheKey) {
    ExperimentRunner runner(testing::experimentRegistry());
    QString error;
    ExperimentSpec spec = *parseExperiment(kGood, &error);
    spec.sweepValues[1] = 1.5;
    EXPECT_FALSE(runner.check(spec, &error));
    EXPECT_EQ(error, "sweep.values[1]: parameter 'gamma': 1.5 is out of range [0, 1]");
    spec = *parseExperiment(kGood, &error);
    spec.sweepKey = "alpha";
    EXPECT_FALSE(runner.check(spec, &error));
    EXPECT_EQ(error, "sweep.parameter: the algorithm valueiteration has no parameter \"alpha\"");
    spec = *parseExperiment(kGood, &error);
    spec.algorithm = "nosuch";
    EXPECT_FALSE(runner.check(spec, &error));
    EXPECT_TRUE(error.startsWith("algorithm.plugin: unknown algorithm \"nosuch\"")) << error.toStdString();
    spec = *parseExperiment(kGood, &error);
    spec.environmentParameters["world"] = "preset:nowhere";
    EXPECT_FALSE(runner.check(spec, &error));
    EXPECT_TRUE(error.startsWith("environment.parameters: ")) << error.toStdString();
}

// 999 seeds x 9,999,999 steps x 2 values kept every step of every run until the machine's memory was gone (the
// walk measured some 500 MB per finished run of 10 M steps): refused before it starts, with the estimate.
TEST(ExperimentSpec, AnExperimentLargerThanTheMemoryIsRefusedWithTheEstimate) {
    const QLocale locale;
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    ExperimentRunner runner(testing::experimentRegistry());
    QString error;
    ExperimentSpec spec = *parseExperiment(kGood, &error);
    EXPECT_TRUE(runner.check(spec, &error)) << error.toStdString();
    spec.seeds.clear();
    for (uint32_t s = 1; s <= 999; ++s) spec.seeds.push_back(s);
    spec.steps = 9999999;
    // Some 50 bytes per step and run, as measured: a step row (48 bytes) and the summary's copy of it.
    const double perStep = estimatedMemoryBytes(spec) / (1998.0 * 9999999.0);
    EXPECT_GT(perStep, 40);
    EXPECT_LT(perStep, 80);
    EXPECT_FALSE(runner.check(spec, &error));
    EXPECT_TRUE(error.startsWith("steps: 1,998 runs of 9,999,999 steps would keep about 1")) << error.toStdString();
    EXPECT_TRUE(error.contains("this machine can spare; use fewer values, seeds or steps")) << error.toStdString();
    // The CLI's run refuses it the same way, before any run.
    ExperimentOptions options;
    EXPECT_FALSE(runner.run(spec, options, &error).has_value());
    EXPECT_TRUE(error.startsWith("steps: 1,998 runs")) << error.toStdString();
    QLocale::setDefault(locale);
}

TEST(ExperimentSpec, TheShippedFilesLoadAndCheck) {
    ExperimentRunner runner(testing::experimentRegistry());
    for (const char* name : {"gamma", "epsilon", "surfaces", "models", "design"}) {
        const ExperimentSpec spec = testing::shippedExperiment(QString::fromLatin1(name));
        QString error;
        EXPECT_TRUE(runner.check(spec, &error)) << name << ": " << error.toStdString();
        EXPECT_GE(spec.seeds.size(), 20u) << name;
    }
}

const char* const kTables = R"({
    "environment": {"plugin": "crawler-table", "parameters": {"table": "flat"}},
    "algorithm": {"plugin": "valueiteration", "parameters": {"gamma": 0.95}},
    "steps": 100, "seeds": 2,
    "sweep": {"parameter": "environment.table", "values": ["flat", "rough", "my/designed.world.json"]}
})";

TEST(ExperimentSpec, AnEnvironmentParameterSweepSetsTheEnvironmentNotTheAgent) {
    QString error;
    const std::optional<ExperimentSpec> spec = parseExperiment(kTables, &error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_TRUE(spec->sweepsEnvironment());
    EXPECT_EQ(spec->valueCount(), 3);
    EXPECT_EQ(spec->environmentFor(1), "crawler-table");
    EXPECT_EQ(spec->environmentParametersFor(1).value("table").toString(), "rough");
    EXPECT_FALSE(spec->algorithmParametersFor(1).contains("table"));
    EXPECT_FALSE(spec->algorithmParametersFor(1).contains("environment.table"));
    EXPECT_DOUBLE_EQ(spec->algorithmParametersFor(1).value("gamma").toDouble(), 0.95);
    // A world file is called by its name: the results' labels become file names (policies/LABEL-seedS.json).
    EXPECT_EQ(spec->valueLabel(0), "flat");
    EXPECT_EQ(spec->valueLabel(2), "designed");

    ExperimentSpec bad = *spec;
    bad.sweepKey = "environment.tabel";
    ExperimentRunner runner(testing::experimentRegistry());
    EXPECT_FALSE(runner.check(bad, &error));
    EXPECT_EQ(error, "sweep.parameter: the environment crawler-table has no parameter \"tabel\"");
    EXPECT_FALSE(runner.check(*spec, &error)) << "my/designed.world.json does not exist";
    EXPECT_TRUE(error.startsWith("sweep.values[2]: ")) << error.toStdString();
}

TEST(ExperimentSpec, AnEnvironmentSweepComparesPlugins) {
    const QString text = QString::fromUtf8(kTables).replace(
        R"("parameter": "environment.table", "values": ["flat", "rough", "my/designed.world.json"])",
        R"("parameter": "environment", "values": [
            {"label": "table", "plugin": "crawler-table", "parameters": {"table": "flat"}},
            {"plugin": "crawler", "parameters": {"surface": "snow"}}])");
    QString error;
    const std::optional<ExperimentSpec> spec = parseExperiment(text.toUtf8(), &error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->valueCount(), 2);
    EXPECT_EQ(spec->valueLabel(0), "table");
    EXPECT_EQ(spec->valueLabel(1), "crawler");  // the plugin id when no label is given
    EXPECT_EQ(spec->environmentFor(1), "crawler");
    EXPECT_EQ(spec->environmentParametersFor(1).value("surface").toString(), "snow");
    EXPECT_FALSE(spec->environmentParametersFor(1).contains("table"));
    ExperimentRunner runner(testing::experimentRegistry());
    EXPECT_TRUE(runner.check(*spec, &error)) << error.toStdString();
    const ExperimentResults results = testing::runExperiment(*spec, 1);
    ASSERT_EQ(results.values.size(), 2u);
    EXPECT_EQ(results.runs[2].log.steps(), 100);
    // Each value is planned on its own environment: flat's 0.4 gait, and the snow crawler's 2.334
    // (docs/crawler.md, "Learned gaits", at γ 0.9; more at 0.95 is allowed, never less).
    EXPECT_NEAR(results.values[0].optimalAverage, 0.4, 1e-4);
    EXPECT_GT(results.values[1].optimalAverage, 2.3);

    ExperimentSpec unknown = *spec;
    unknown.sweepEnvironments[1].plugin = "nosuch";
    EXPECT_FALSE(runner.check(unknown, &error));
    EXPECT_TRUE(error.startsWith("sweep.values[1].plugin: unknown environment \"nosuch\"")) << error.toStdString();
}

TEST(ExperimentSpec, EnvironmentSweepErrorsNameTheValue) {
    auto errorOfSweep = [](const QString& sweep) {
        QString text = QString::fromUtf8(kTables);
        text.replace(R"({"parameter": "environment.table", "values": ["flat", "rough", "my/designed.world.json"]})",
                     sweep);
        QString error;
        EXPECT_FALSE(parseExperiment(text.toUtf8(), &error).has_value()) << sweep.toStdString();
        return error;
    };
    EXPECT_EQ(errorOfSweep(R"({"parameter": "environment", "values": ["flat"]})"),
              "sweep.values[0]: expected {\"label\": NAME, \"plugin\": ID, \"parameters\": {...}}, got \"flat\"");
    EXPECT_EQ(errorOfSweep(R"({"parameter": "environment", "values": [{"parameters": {}}]})"),
              "sweep.values[0].plugin: missing (an environment plugin id)");
    EXPECT_EQ(errorOfSweep(R"({"parameter": "environment", "values": [{"plugin": "crawler"}, {"plugin": "crawler"}]})"),
              "sweep.values[1].label: \"crawler\" is used twice (give each environment its own \"label\")");
    EXPECT_EQ(errorOfSweep(R"({"parameter": "environment", "values": [{"plugin": "crawler", "surface": "snow"}]})"),
              "sweep.values[0].surface: unknown key (expected one of label, plugin, parameters)");
    EXPECT_EQ(errorOfSweep(R"({"parameter": "environment.table", "values": ["a/x.world.json", "b/x.world.json"]})"),
              "sweep.values[1]: two values are both called \"x\"");
}

TEST(ExperimentSpec, WorldFilesAreReadFromTheExperimentsFolder) {
    // design.experiment.json names "slippery-table.world.json", which lies beside it, not in the working folder.
    const ExperimentSpec spec = testing::shippedExperiment(QStringLiteral("design"));
    EXPECT_EQ(spec.environmentParametersFor(1).value("table").toString(),
              QStringLiteral(CRAWLERLAB_SOURCE_DIR "/experiments/slippery-table.world.json"));
    EXPECT_EQ(spec.environmentParametersFor(0).value("table").toString(), "flat");
    EXPECT_EQ(spec.valueLabel(1), "slippery-table");
}

}  // namespace
}  // namespace crawlerlab
