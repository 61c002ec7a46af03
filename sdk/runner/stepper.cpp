// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/runner/stepper.h"

#include <QLocale>
#include <exception>

#include "sdk/plugin/run_stopped.h"

namespace crawlerlab {

using core::ActionMask;
using core::StateId;

RunStopped::~RunStopped() = default;
EnvironmentCallFailed::~EnvironmentCallFailed() = default;

namespace {
// Marks the step() or begin() it lives in: the messages say "after step N" (the failing step is not one the
// counter shows) or "at the start" while it runs.
struct StepScope {
    bool& flag;
    explicit StepScope(bool& f) : flag(f) { flag = true; }
    ~StepScope() { flag = false; }
};
}  // namespace

QString Stepper::actionList(ActionMask mask) {
    QStringList names;
    for (int a = 0; a < core::kActionCount; ++a)
        if (core::hasAction(mask, a)) names << QString::fromLatin1(core::actionName(a));
    return names.join(QStringLiteral(", "));
}

void Stepper::attach(Environment& environment, Agent& agent, long long episodeStepLimit, const PluginNames& names) {
    environment_ = &environment;
    agent_ = &agent;
    names_ = names;
    episodeStepLimit_ = episodeStepLimit;
    state_ = core::kNoState;
    episodeSteps_ = 0;
    stepsLogged_ = 0;
    stepsBefore_ = 0;
    states_ = 0;
    failure_.clear();
    marks_.setNames(names.agent, names.environment, names.run);
}

void Stepper::calling(bool agent, const char* function) {
    call_ = {agent, function};
    long long step = 0;
    const plugin_calls::Phase now = phase(&step);
    marks_.enter(agent ? plugin_calls::Callee::Agent : plugin_calls::Callee::Environment, function, now, step);
}

QString Stepper::pluginName(plugin_calls::Callee callee, const QString& id) {
    switch (callee) {
    case plugin_calls::Callee::Agent: return id.isEmpty() ? tr("the agent") : tr("the agent %1").arg(id);
    case plugin_calls::Callee::Environment:
        return id.isEmpty() ? tr("the environment") : tr("the environment %1").arg(id);
    case plugin_calls::Callee::PluginFile: break;
    }
    return tr("the plugin file %1").arg(id);
}

QString Stepper::agentName() const {
    return pluginName(plugin_calls::Callee::Agent, names_.agent);
}

QString Stepper::environmentName() const {
    return pluginName(plugin_calls::Callee::Environment, names_.environment);
}

plugin_calls::Phase Stepper::phase(long long* step) const {
    using plugin_calls::Phase;
    *step = stepsBefore_ + stepsLogged_;  // the steps done, also while the next one runs
    if (inStep_) return Phase::InStep;
    if (beginning_ || states_ == 0) return Phase::Start;
    return stepsLogged_ > 0 ? Phase::AfterStep : Phase::BeforeFirstStep;
}

QString Stepper::whereText(plugin_calls::Phase phase, long long step) {
    using plugin_calls::Phase;
    switch (phase) {
    case Phase::InStep: return step > 0 ? tr("after step %1").arg(QLocale().toString(step)) : tr("in the first step");
    case Phase::AfterStep: return tr("after step %1").arg(QLocale().toString(step));
    case Phase::BeforeFirstStep: return tr("before the first step");
    case Phase::Start:
    case Phase::Loading: break;
    }
    return tr("at the start");
}

// The steps are the ones the log holds, which is what every step counter shows (the GUI's, the CLI's lines):
// a step that fails is not counted, so naming it "step N + 1" would name a step nobody saw. A step whose values
// went wrong was logged before the check, and so is named.
QString Stepper::where() const {
    long long step = 0;
    const plugin_calls::Phase now = phase(&step);
    return whereText(now, step);
}

QString Stepper::stateName(StateId state) const {
    const int cols = states_ > 0 ? cols_ : 0;
    if (cols <= 0 || state < 0) return tr("state %1").arg(state);
    return tr("state %1 (row %2, column %3)").arg(state).arg(state / cols).arg(state % cols);
}

// What the exception being handled says to the student; called only inside a catch block. A RunStopped is a
// plugin's own message about the setup (values diverge at γ = 1) and is shown as it is, after the step.
QString Stepper::messageOfCurrentException() const {
    const QString who = call_.agent ? agentName() : environmentName();
    const QString function = QString::fromLatin1(call_.function);
    try {
        throw;
    } catch (const RunStopped& e) {
        return tr("%1: %2").arg(where(), QString::fromUtf8(e.what()));
    } catch (const EnvironmentCallFailed& e) {
        const QString called = QString::fromLatin1(e.function());
        if (!e.known()) return tr("%1: %2 threw an unknown exception in %3()").arg(where(), environmentName(), called);
        return tr("%1: %2 threw an exception in %3(): %4")
            .arg(where(), environmentName(), called, QString::fromLocal8Bit(e.what()));
    } catch (const std::exception& e) {
        return tr("%1: %2 threw an exception in %3(): %4")
            .arg(where(), who, function, QString::fromLocal8Bit(e.what()));
    } catch (...) {
        return tr("%1: %2 threw an unknown exception in %3()").arg(where(), who, function);
    }
}

bool Stepper::begin(QString* error) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    const StepScope scope(beginning_);
    failure_.clear();
    inStep_ = false;
    states_ = 0;
    stepsLogged_ = 0;
    episodeSteps_ = 0;
    try {
        calling(false, "rows");
        const int rows = environment_->rows();
        calling(false, "cols");
        const int cols = environment_->cols();
        if (rows <= 0 || cols <= 0 || rows > 65536 || cols > 65536 || static_cast<long long>(rows) * cols > (1 << 26)) {
            failure_ = tr("%1: %2 has a grid of %3 x %4 states").arg(where(), environmentName()).arg(rows).arg(cols);
        } else {
            calling(false, "model");
            const EnvironmentInfo info = EnvironmentInfo::of(*environment_);
            calling(true, "reset");
            QString refusal;
            if (!agent_->reset(info, &refusal)) {
                if (error) *error = refusal;
                return false;
            }
            cols_ = cols;
            states_ = rows * cols;
            startEpisode();
        }
    } catch (...) {
        failure_ = messageOfCurrentException();
    }
    if (failure_.isEmpty()) return true;
    states_ = 0;
    if (error) *error = failure_;
    return false;
}

bool Stepper::startEpisode() {
    calling(false, "reset");
    const StateId start = environment_->reset();
    episodeSteps_ = 0;
    if (start >= 0 && start < states_) {
        state_ = start;
        return true;
    }
    failure_ = tr("%1: %2 started an episode in state %3, outside its %4 states")
                   .arg(where(), environmentName())
                   .arg(start)
                   .arg(states_);
    return false;
}

StepReport Stepper::step(MetricLog& log) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    failure_.clear();
    stepsLogged_ = log.steps();
    if (states_ == 0)
        return failed(tr("%1: the run has not begun (%2 refused or failed at the start)").arg(where(), agentName()));
    const StepScope scope(inStep_);
    try {
        StepReport report;
        calling(true, "act");
        const int action = agent_->act(state_);
        calling(false, "availableActions");
        const ActionMask available = environment_->availableActions(state_);
        if (action == -1) {
            if (available != 0)
                return failed(tr("%1: %2 chose no action in %3, which has actions (%4)")
                                  .arg(where(), agentName(), stateName(state_), actionList(available)));
            // A dead end where the episode began (no step taken since) is its start: ending the episode would
            // count one that never was, and come back to the same dead end (a 1 x 1 world showed "Episode 3" at
            // "Step 0" after three tries).
            if (episodeSteps_ == 0)
                return failed(tr("%1: the start %2 has no action to take").arg(where(), stateName(state_)));
            // A dead end: the episode is over without an action.
            if (!endEpisode(log)) return failed(failure_);
            calling(false, "availableActions");
            if (environment_->availableActions(state_) == 0)
                return failed(tr("%1: the start %2 has no action to take").arg(where(), stateName(state_)));
            report.status = StepReport::Status::DeadEnd;
            report.episodeEnded = true;
            return report;
        }
        if (action < 0 || action >= core::kActionCount)
            return failed(tr("%1: %2 chose action %3 in %4, which is none of up, down, left, right (0 to 3)")
                              .arg(where(), agentName())
                              .arg(action)
                              .arg(stateName(state_)));
        if (!core::hasAction(available, action))
            return failed(
                tr("%1: %2 chose %3 in %4, which is not available there")
                    .arg(where(), agentName(), QString::fromLatin1(core::actionName(action)), stateName(state_)));
        calling(false, "step");
        const StepResult result = environment_->step(state_, action);
        if (result.next == core::kNoState)
            return failed(
                tr("%1: %2 refused %3 in %4, which it lists as available")
                    .arg(where(), environmentName(), QString::fromLatin1(core::actionName(action)), stateName(state_)));
        if (result.next < 0 || result.next >= states_)
            return failed(tr("%1: %2 went to state %3 after %4 in %5, outside its %6 states")
                              .arg(where(), environmentName())
                              .arg(result.next)
                              .arg(QString::fromLatin1(core::actionName(action)), stateName(state_))
                              .arg(states_));
        if (!core::isFiniteValue(result.reward))
            return failed(
                tr("%1: %2 returned a reward that is not a number for %3 in %4")
                    .arg(where(), environmentName(), QString::fromLatin1(core::actionName(action)), stateName(state_)));
        report.transition = {state_, action, result.reward, result.next, result.terminal};
        calling(true, "learn");
        agent_->learn(report.transition);
        calling(true, "stepInfo");
        report.info = agent_->stepInfo();
        // Logged before the check, so the log shows the step whose values went wrong.
        log.addStep(state_, action, result.reward, report.info.epsilon, report.info.residual);
        stepsLogged_ = log.steps();
        if (!core::isFiniteValue(report.info.residual) || !core::isFiniteValue(report.info.epsilon))
            return failed(tr("%1: the values of %2 are no longer finite (NaN or infinity)").arg(where(), agentName()));
        ++episodeSteps_;
        report.status = StepReport::Status::Learned;
        // A dead end (no action in `next`) shows at the next act(), which returns -1.
        if (result.terminal || (episodeStepLimit_ > 0 && episodeSteps_ >= episodeStepLimit_)) {
            if (!endEpisode(log)) return failed(failure_);
            report.episodeEnded = true;
        } else {
            state_ = result.next;
        }
        stepsLogged_ = log.steps();
        return report;
    } catch (...) {
        return failed(messageOfCurrentException());
    }
}

bool Stepper::endEpisode(MetricLog& log) {
    calling(true, "endEpisode");
    agent_->endEpisode();
    log.endEpisode();
    return startEpisode();
}

StepReport Stepper::failed(const QString& message) {
    failure_ = message;
    return StepReport();
}

bool Stepper::failBetween(const QString& message, QString* error) {
    failure_ = message;
    if (error) *error = message;
    return false;
}

}  // namespace crawlerlab
