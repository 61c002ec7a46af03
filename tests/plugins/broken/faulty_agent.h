// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An agent that breaks the way a student's agent does, after some good steps: its act() throws, picks an action
// the state does not have (or none, or one that is not an action), its learn() throws, its values turn NaN, or
// its reset() or snapshot() break from the start. The plugin test-faulty (faulty_plugin.cpp) makes it from
// parameters, so the GUI's runner, `crawlerlab-cli learn` and an experiment all load the same broken agent; the
// runner tests make it directly. Until it breaks it takes each state's first action.
#include <unistd.h>

#include <QByteArray>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <thread>

#include "sdk/plugin/agent.h"

namespace crawlerlab::testing {

enum class Fault {
    Throw,
    NaNResidual,
    UnavailableAction,
    NoAction,
    NotAnAction,
    ThrowInLearn,
    ThrowInReset,
    ThrowInSnapshot,
    EmptySnapshot,
    ShortSnapshot,
    NaNValue,             ///< V of state 3 is NaN in every snapshot
    UnavailableInPolicy,  ///< every snapshot's policy for state 0 holds up too, which state 0 does not have
    // Faults no process survives (fault_cases.h: kProcessFaultCases), in act():
    Segfault,              ///< a segmentation fault
    Abort,                 ///< std::abort(), as a failed assert() does
    Exit0,                 ///< std::exit(0): the process ends "successfully" in the middle of the run
    Hang,                  ///< never returns
    IgnoreSignalsAndHang,  ///< ignores SIGINT, SIGTERM and SIGHUP, then never returns
    RaiseSigterm,          ///< raises SIGTERM on its own process, as if someone had sent it
    ForkAndSleep,          ///< forks a process that sleeps for minutes (its pid in $CRAWLERLAB_TEST_FAULTY_PIDFILE)
                           ///< and goes on learning
    CrashInAThreadLater,   ///< starts a thread that crashes (SIGSEGV) a fifth of a second after act() returned
};

class FaultyAgent : public Agent {
public:
    FaultyAgent(Fault fault, long long goodSteps) : fault_(fault), goodSteps_(goodSteps) {}

    bool reset(const EnvironmentInfo& info, QString*) override {
        if (fault_ == Fault::ThrowInReset) throw std::runtime_error("student bug in reset()");
        info_ = info;
        acts_ = 0;
        learns_ = 0;
        return true;
    }
    int act(core::StateId s) override {
        const core::ActionMask available = info_.availableActions(s);
        if (++acts_ <= goodSteps_) return core::firstAction(available);
        switch (fault_) {
        case Fault::Throw: throw std::runtime_error("student bug in act()");
        case Fault::NoAction: return -1;
        case Fault::NotAnAction: return 7;
        case Fault::Segfault: std::raise(SIGSEGV); return core::firstAction(available);
        case Fault::Abort: std::abort();
        case Fault::Exit0: std::exit(0);
        case Fault::Hang:
            for (;;) pause();
        case Fault::IgnoreSignalsAndHang:
            for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, SIG_IGN);
            for (;;) pause();
        case Fault::RaiseSigterm: std::raise(SIGTERM); return core::firstAction(available);
        case Fault::ForkAndSleep:
            if (acts_ == goodSteps_ + 1) leaveAProcessBehind();
            return core::firstAction(available);
        case Fault::CrashInAThreadLater:
            if (acts_ == goodSteps_ + 1)
                std::thread([] {
                    std::this_thread::sleep_for(std::chrono::milliseconds(200));
                    std::raise(SIGSEGV);
                }).detach();
            return core::firstAction(available);
        case Fault::UnavailableAction:
            for (int a = 0; a < core::kActionCount; ++a)
                if (!core::hasAction(available, a)) return a;
            return core::firstAction(available);
        default: return core::firstAction(available);
        }
    }
    void learn(const Transition&) override {
        if (++learns_ > goodSteps_ && fault_ == Fault::ThrowInLearn) throw std::runtime_error("student bug in learn()");
    }
    StepInfo stepInfo() const override {
        StepInfo i;
        if (acts_ > goodSteps_ && fault_ == Fault::NaNResidual) i.residual = std::numeric_limits<float>::quiet_NaN();
        return i;
    }
    AgentSnapshot snapshot() const override {
        if (fault_ == Fault::ThrowInSnapshot) throw std::runtime_error("student bug in snapshot()");
        if (fault_ == Fault::EmptySnapshot) return {};
        // A policy for the experiment's greedy-cycle measurements: what act() takes while it is good.
        AgentSnapshot s;
        s.values.assign(info_.stateCount(), 0);
        for (core::StateId state = 0; state < info_.stateCount(); ++state) {
            const int first = core::firstAction(info_.availableActions(state));
            s.policy.push_back(first < 0 ? core::ActionMask(0) : core::actionBit(first));
        }
        if (fault_ == Fault::ShortSnapshot) s.policy.pop_back();
        if (fault_ == Fault::NaNValue && s.values.size() > 3) s.values[3] = std::numeric_limits<float>::quiet_NaN();
        if (fault_ == Fault::UnavailableInPolicy && !s.policy.empty()) s.policy[0] |= core::actionBit(0);
        return s;
    }
    bool setParameters(const ParameterSet&, QString*) override { return true; }
    void seed(uint32_t) override {}

private:
    static void leaveAProcessBehind() {
        const pid_t pid = fork();
        if (pid == 0) {
            sleep(300);
            _exit(0);
        }
        if (FILE* f = std::fopen(qgetenv("CRAWLERLAB_TEST_FAULTY_PIDFILE").constData(), "w")) {
            std::fprintf(f, "%d\n", int(pid));
            std::fclose(f);
        }
    }

    Fault fault_;
    long long goodSteps_;
    long long acts_ = 0;
    long long learns_ = 0;
    EnvironmentInfo info_;
};

/** The fault named by the plugin's "fault" parameter (fault_cases.h lists the names). */
inline Fault faultNamed(const QString& name) {
    static const std::pair<const char*, Fault> kNames[] = {
        {"nan-residual", Fault::NaNResidual},
        {"unavailable-action", Fault::UnavailableAction},
        {"no-action", Fault::NoAction},
        {"not-an-action", Fault::NotAnAction},
        {"throw-in-learn", Fault::ThrowInLearn},
        {"throw-in-reset", Fault::ThrowInReset},
        {"throw-in-snapshot", Fault::ThrowInSnapshot},
        {"empty-snapshot", Fault::EmptySnapshot},
        {"short-snapshot", Fault::ShortSnapshot},
        {"nan-value", Fault::NaNValue},
        {"unavailable-in-policy", Fault::UnavailableInPolicy},
        {"segfault", Fault::Segfault},
        {"abort", Fault::Abort},
        {"exit-0", Fault::Exit0},
        {"hang", Fault::Hang},
        {"ignore-signals-and-hang", Fault::IgnoreSignalsAndHang},
        {"raise-sigterm", Fault::RaiseSigterm},
        {"fork-and-sleep", Fault::ForkAndSleep},
        {"crash-in-a-thread-later", Fault::CrashInAThreadLater},
    };
    for (const auto& [text, fault] : kNames)
        if (name == QLatin1String(text)) return fault;
    return Fault::Throw;
}

}  // namespace crawlerlab::testing
