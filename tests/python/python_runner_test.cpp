// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The runner's thread and the GIL: a Python agent's thread holds the GIL only inside its calls into Python, and
// two Python agents on two runners share the one interpreter without disturbing each other's runs.
#include <gtest/gtest.h>

#pragma push_macro("slots")
#undef slots
#include <Python.h>
#pragma pop_macro("slots")

#include <atomic>

#include "python_test_support.h"

using namespace crawlerlab;
using namespace crawlerlab::testing;

namespace {

// A grid world that notes whether its caller holds the GIL; the runner calls it between the agent's calls.
class GilWatchingEnvironment : public Environment {
public:
    explicit GilWatchingEnvironment(std::unique_ptr<Environment> inner) : inner_(std::move(inner)) {}
    QString name() const override { return inner_->name(); }
    int rows() const override { return inner_->rows(); }
    int cols() const override { return inner_->cols(); }
    core::StateId reset() override {
        note();
        return inner_->reset();
    }
    core::ActionMask availableActions(core::StateId state) const override { return inner_->availableActions(state); }
    StepResult step(core::StateId state, int action) override {
        note();
        return inner_->step(state, action);
    }
    void seed(uint32_t seed) override { inner_->seed(seed); }
    const World* model() const override { return inner_->model(); }

    static std::atomic<long long> calls, heldTheGil;

private:
    static void note() {
        ++calls;
        if (PyGILState_Check()) ++heldTheGil;
    }
    std::unique_ptr<Environment> inner_;
};
std::atomic<long long> GilWatchingEnvironment::calls{0}, GilWatchingEnvironment::heldTheGil{0};

}  // namespace

TEST(PythonAgentRunner, HoldsTheGilOnlyWhileItCallsPython) {
    GilWatchingEnvironment::calls = 0;
    GilWatchingEnvironment::heldTheGil = 0;
    const RunSnapshot s = runThroughRunner(std::make_unique<GilWatchingEnvironment>(gridWorld("preset:cliff")),
                                           pythonAgent(templateAgent()), 2000);
    ASSERT_TRUE(s.failure.isEmpty()) << s.failure.toStdString();
    EXPECT_EQ(s.steps, 2000);
    EXPECT_GE(GilWatchingEnvironment::calls.load(), 2000);
    EXPECT_EQ(GilWatchingEnvironment::heldTheGil.load(), 0) << "the environment was stepped with the GIL held";
    // And when the run is over, this thread takes the GIL at once: nobody kept it.
    const PyGILState_STATE state = PyGILState_Ensure();
    EXPECT_EQ(PyGILState_Check(), 1);
    PyGILState_Release(state);
}

TEST(PythonAgentRunner, TwoPythonAgentsLearnAtOnceExactlyAsEachDoesAlone) {
    const auto agent = [](uint32_t seed) { return pythonAgent(templateAgent(), {{"epsilon", 0.2}}, seed); };
    const long long steps = 20000;
    // Episodes of 10000 steps, as runThroughRunner() cuts them: the second one starts at the start cell again.
    RunnerOptions options;
    options.episodeStepLimit = 10000;
    const RunSnapshot aloneOne = runThroughRunner(gridWorld("preset:flat", 1), agent(1), steps);
    const RunSnapshot aloneTwo = runThroughRunner(gridWorld("preset:flat", 2), agent(2), steps);
    Runner one, two;
    QString error;
    ASSERT_TRUE(one.setup(gridWorld("preset:flat", 1), agent(1), options, &error)) << error.toStdString();
    ASSERT_TRUE(two.setup(gridWorld("preset:flat", 2), agent(2), options, &error)) << error.toStdString();
    one.run(steps);
    two.run(steps);
    one.waitForIdle();
    two.waitForIdle();
    EXPECT_EQ(one.snapshot().agent.q, aloneOne.agent.q);
    EXPECT_EQ(two.snapshot().agent.q, aloneTwo.agent.q);
    EXPECT_NE(aloneOne.agent.q, aloneTwo.agent.q) << "two seeds, two runs";
    EXPECT_EQ(aloneOne.steps, steps);
    EXPECT_EQ(one.snapshot().steps, steps);
    EXPECT_EQ(two.snapshot().steps, steps);
    EXPECT_EQ(one.snapshot().cumulative, aloneOne.cumulative);
    EXPECT_EQ(two.snapshot().cumulative, aloneTwo.cumulative);
}
