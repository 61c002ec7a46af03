// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The python agent plugin under test: the in-tree plugins, the test agents in tests/python/agents/, and runs of
// an agent through the SDK's Runner (the one the GUI and the CLI drive).
#include <gtest/gtest.h>

#include <QFile>
#include <QString>
#include <memory>

#include "sdk/plugin/registry.h"
#include "sdk/plugin/script_agent.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::testing {

inline QString agentFile(const char* name) {
    return QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/python/agents/") + QLatin1String(name);
}
inline QString templateAgent() {
    return QStringLiteral(CRAWLERLAB_SOURCE_DIR "/templates/python-agent/q_learning_agent.py");
}

inline PluginRegistry& plugins() {
    static PluginRegistry* registry = [] {
        auto* r = new PluginRegistry;
        r->setSearchPaths({QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/plugins")});
        r->scan();
        return r;
    }();
    return *registry;
}

inline std::unique_ptr<Environment> gridWorld(const QString& world, uint32_t seed = 1) {
    QString error;
    auto e = plugins().environmentPlugin("gridworld")->create({{"world", world}}, &error);
    EXPECT_TRUE(e) << error.toStdString();
    if (e) e->seed(seed);
    return e;
}

/** A Python agent of `file` with `parameters` (the file's own among them); null and a test failure otherwise. */
inline std::unique_ptr<Agent> pythonAgent(const QString& file, ParameterSet parameters = {}, uint32_t seed = 1) {
    parameters[QLatin1String(scriptFileKey())] = file;
    QString error;
    auto a = plugins().agentPlugin("python")->create(parameters, &error);
    EXPECT_TRUE(a) << error.toStdString();
    if (a) a->seed(seed);
    return a;
}

/** Runs `steps` steps (or `episodes` episodes when > 0) through a fresh Runner and returns its last snapshot. */
inline RunSnapshot runThroughRunner(std::unique_ptr<Environment> environment, std::unique_ptr<Agent> agent,
                                    long long steps, long long episodes = 0, long long episodeStepLimit = 10000) {
    Runner runner;
    RunnerOptions options;
    options.episodeStepLimit = episodeStepLimit;
    QString error;
    if (!runner.setup(std::move(environment), std::move(agent), options, &error)) {
        RunSnapshot failed;
        failed.failure = QStringLiteral("setup: ") + error;
        return failed;
    }
    if (episodes > 0) runner.runEpisodes(episodes);
    else runner.run(steps);
    runner.waitForIdle();
    return runner.snapshot();
}

/** Writes `text` to `path`, replacing it. */
inline void writeFile(const QString& path, const QByteArray& text) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
    file.write(text);
}

}  // namespace crawlerlab::testing
