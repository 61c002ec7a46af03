// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A student's plugin that throws in the middle of a run: the run stops, the
// window shows the message and keeps working.
#include <QAction>
#include <stdexcept>

#include "app/gui/error_banner.h"
#include "app/gui/run_controls.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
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
}  // namespace

TEST_F(GuiTest, APluginFailureStopsTheRunAndShowsTheMessage) {
    // The window's own world with a broken agent, handed to the runner as a plugin's would be.
    QString error;
    std::unique_ptr<Environment> environment =
        session->registry().environmentPlugin("gridworld")->create({{"world", "preset:flat"}}, &error);
    ASSERT_TRUE(environment) << error.toStdString();
    ASSERT_TRUE(runner().setup(std::move(environment), std::make_unique<ThrowingAgent>(), {}, &error));
    window->runControls()->fullSpeedAction()->trigger();
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 10000));
    EXPECT_TRUE(window->errorBanner()->message().contains("student bug in act()"))
        << window->errorBanner()->message().toStdString();
    settle();
    EXPECT_FALSE(runner().isRunning());
    EXPECT_TRUE(window->runControls()->fullSpeedAction()->isEnabled());

    // Reset brings back the chosen plugins and a working run.
    window->runControls()->resetAction()->trigger();
    window->runControls()->nextAction()->trigger();
    settle();
    EXPECT_EQ(runner().snapshot().steps, 1);
    EXPECT_TRUE(runner().snapshot().failure.isEmpty());
}

}  // namespace crawlerlab::gui::testing
