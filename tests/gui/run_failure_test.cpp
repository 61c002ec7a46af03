// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A student's plugin that throws in the middle of a run: the run stops, the
// window shows the message and keeps working.
#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <limits>
#include <stdexcept>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/window/error_banner.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
// The number the step counter shows ("Step 1,234"), as digits.
QString counterDigits(const MainWindow& window) {
    const auto* counter = window.findChild<QLabel*>(QStringLiteral("stepCounter"));
    return counter ? counter->text().remove(QRegularExpression(QStringLiteral("[^0-9]"))) : QString();
}

class ThrowingAgent : public Agent {
public:
    bool reset(const EnvironmentInfo& environment, QString*) override {
        states_ = environment.stateCount();
        available_ = environment.availableActions;
        steps_ = 0;
        return true;
    }
    int act(core::StateId state) override {
        if (++steps_ > 50) throw std::runtime_error("student bug in act()");
        return core::firstAction(available_(state));
    }
    void learn(const Transition&) override {}
    AgentSnapshot snapshot() const override {
        AgentSnapshot snapshot;
        snapshot.values.assign(states_, 0);
        snapshot.policy.assign(states_, 0);
        snapshot.steps = steps_;
        return snapshot;
    }
    bool setParameters(const ParameterSet&, QString*) override { return true; }
    void seed(uint32_t) override {}

private:
    std::function<core::ActionMask(core::StateId)> available_;
    int states_ = 0;
    long long steps_ = 0;
};

// A student's agent whose values turn NaN after 30 steps (a division by a zero count, say).
class NaNAgent : public ThrowingAgent {
public:
    int act(core::StateId state) override {
        ++steps_;
        return core::firstAction(available_(state));
    }
    bool reset(const EnvironmentInfo& environment, QString* error) override {
        available_ = environment.availableActions;
        return ThrowingAgent::reset(environment, error);  // its snapshot: V = 0 for every state
    }
    StepInfo stepInfo() const override {
        StepInfo info;
        if (steps_ > 30) info.residual = std::numeric_limits<float>::quiet_NaN();
        return info;
    }

private:
    std::function<core::ActionMask(core::StateId)> available_;
    long long steps_ = 0;
};
}  // namespace

TEST_F(GuiTest, APluginFailureStopsTheRunAndShowsTheMessage) {
    // The window's own world with a broken agent, handed to the runner as a plugin's would be.
    // The window on the grid world first: its views then draw no robot of an environment the runner lets go.
    ASSERT_TRUE(window->chooseEnvironment(QStringLiteral("gridworld")));
    QString error;
    std::unique_ptr<Environment> environment =
        session->registry().environmentPlugin("gridworld")->create({{"world", "preset:flat"}}, &error);
    ASSERT_TRUE(environment) << error.toStdString();
    ASSERT_TRUE(runner().setup(std::move(environment), std::make_unique<ThrowingAgent>(), {}, &error));
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_F);  // full speed
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 10000));
    // The 51st act() throws: 50 steps were done, and the banner says so in the counter's words.
    EXPECT_EQ(window->errorBanner()->message().toStdString(),
              "The run stopped: after step 50: the agent threw an exception in act(): student bug in act()");
    settle();
    EXPECT_EQ(counterDigits(*window), QStringLiteral("50"));
    EXPECT_FALSE(runner().isRunning());
    EXPECT_TRUE(window->runControls()->fullSpeedAction()->isEnabled());

    // Reset brings back the chosen plugins and a working run.
    window->runControls()->resetAction()->trigger();
    window->runControls()->nextAction()->trigger();
    settle();
    EXPECT_EQ(runner().snapshot().steps, 1);
    EXPECT_TRUE(runner().snapshot().failure.isEmpty());
}

// After Open session the counter goes on from the session's step; a failure's message names the step the
// counter shows, not the steps since the reopen.
TEST_F(GuiTest, AFailureAfterAReopenedSessionNamesTheStepTheCounterShows) {
    ASSERT_TRUE(window->chooseEnvironment(QStringLiteral("gridworld")));
    QString error;
    std::unique_ptr<Environment> environment =
        session->registry().environmentPlugin("gridworld")->create({{"world", "preset:flat"}}, &error);
    ASSERT_TRUE(environment) << error.toStdString();
    ASSERT_TRUE(runner().setup(std::move(environment), std::make_unique<ThrowingAgent>(), {}, &error));
    session->setEarlierCounts(1234567, 0);  // what Open session does after its setup
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_F);
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 10000));
    EXPECT_EQ(window->errorBanner()->message().toStdString(),
              "The run stopped: after step 1,234,617: the agent threw an exception in act(): student bug in act()");
    settle();
    EXPECT_EQ(counterDigits(*window), QStringLiteral("1234617"));
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, NaNFromAPluginStopsTheRunAndShowsTheMessage) {
    // The window on the grid world first: its views then draw no robot of an environment the runner lets go.
    ASSERT_TRUE(window->chooseEnvironment(QStringLiteral("gridworld")));
    QString error;
    std::unique_ptr<Environment> environment =
        session->registry().environmentPlugin("gridworld")->create({{"world", "preset:flat"}}, &error);
    ASSERT_TRUE(environment) << error.toStdString();
    ASSERT_TRUE(runner().setup(std::move(environment), std::make_unique<NaNAgent>(), {}, &error));
    window->runControls()->fullSpeedAction()->trigger();
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 10000));
    // The stepper's words, the same as the CLI's and an experiment's: where (the step), who, what.
    EXPECT_EQ(window->errorBanner()->message().toStdString(),
              "The run stopped: after step 31: the values of the agent are no longer finite (NaN or infinity)");
    settle();
    EXPECT_EQ(runner().snapshot().steps, 31);
    EXPECT_TRUE(window->runControls()->fullSpeedAction()->isEnabled());
}

// The student turns γ up to 1 on the flat surface, as the paper's classroom does with the slider.
TEST_F(GuiTest, GammaOneOnTheFlatSurfaceStopsTheRunAndSaysTheValuesDiverge) {
    auto* gamma = qobject_cast<QDoubleSpinBox*>(window->setupPanel()->agentEditor()->editorFor("gamma"));
    ASSERT_NE(gamma, nullptr);
    gamma->setValue(1.0);
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_F);  // full speed
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 20000));
    const QString message = window->errorBanner()->message();
    // The last step done (the one the counter shows, not the one that was stopped), then the plugin's own words.
    const QRegularExpressionMatch match =
        QRegularExpression(QString::fromUtf8("^The run stopped: after step ([0-9,]+): values diverge: γ = 1 and a "
                                             "cycle with positive reward, so V grows without bound"))
            .match(message);
    ASSERT_TRUE(match.hasMatch()) << message.toStdString();
    EXPECT_TRUE(message.endsWith(QString::fromUtf8("choose γ below 1"))) << message.toStdString();
    settle();
    EXPECT_FALSE(runner().isRunning());
    EXPECT_EQ(match.captured(1).remove(QLatin1Char(',')), counterDigits(*window));
}

TEST_F(GuiTest, GammaOneInThePlannerStopsTheRunAndSaysTheValuesDiverge) {
    SessionChoice choice = session->choice();
    choice.agentParameters["gamma"] = 1.0;
    choice.agentParameters["mode"] = "planner";
    ASSERT_TRUE(window->startWith(choice));
    window->runControls()->fullSpeedAction()->trigger();
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 20000));
    EXPECT_TRUE(window->errorBanner()->message().contains(QString::fromUtf8("values diverge: γ = 1")))
        << window->errorBanner()->message().toStdString();
    settle();
    EXPECT_LT(runner().snapshot().steps, 200);
}

// A 1 x 1 world's start has no action: each try (N, N, F) stops with that message, and no episode is counted
// for it (the counters showed "Episode 3" at "Step 0").
TEST_F(GuiTest, AWorldWhoseStartHasNoActionCountsNoEpisode) {
    const QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("tiny.world.json"));
    QFile world(file);
    ASSERT_TRUE(world.open(QIODevice::WriteOnly));
    world.write(R"({"format": "crawlerlab.world", "version": 1, "name": "t", "rows": 1, "cols": 1, "map": ["S"],
                  "edges": "block", "slip": 0,
                  "rewards": {"up": [[0]], "down": [[0]], "left": [[0]], "right": [[0]]}})");
    world.close();
    ASSERT_TRUE(window->openWorld(file)) << window->errorBanner()->message().toStdString();
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    for (const Qt::Key key : {Qt::Key_N, Qt::Key_N, Qt::Key_F}) {
        window->errorBanner()->dismiss();
        QTest::keyClick(window.get(), key);
        ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 5000));
        settle();
        EXPECT_TRUE(window->errorBanner()->message().endsWith("has no action to take"))
            << window->errorBanner()->message().toStdString();
    }
    processFor(50);
    EXPECT_EQ(runner().snapshot().episodes, 0);
    EXPECT_EQ(window->runControls()->episodeText().toStdString(), "Episode 0");
    EXPECT_EQ(window->runControls()->stepText().toStdString(), "Step 0");
}

}  // namespace crawlerlab::gui::testing
