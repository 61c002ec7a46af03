// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A student's Python class Agent as a CrawlerLab Agent (docs/python.md). reset() loads the file anew and
// constructs Agent(info, **parameters); every other call goes to the Python object's method of the same name,
// holding the GIL for that call only, under the plugin's time limit. A Python exception, a result of the wrong
// type, and a call that runs too long each stop the run with a RunStopped whose text is the student's file and
// line and the traceback; the program goes on.
#include <memory>

#include "call_watch.h"
#include "python_headers.h"
#include "sdk/plugin/agent.h"

namespace crawlerlab::python {

class PythonAgent : public Agent {
public:
    /** `descriptions` are every parameter (the plugin's and the script's), `values` resolved against them. */
    PythonAgent(ParameterDescriptions descriptions, ParameterSet values);
    ~PythonAgent() override;

    bool reset(const EnvironmentInfo& environment, QString* error) override;
    int act(core::StateId state) override;
    void learn(const Transition& transition) override;
    void endEpisode() override;
    AgentSnapshot snapshot() const override;
    StepInfo stepInfo() const override;
    bool setParameters(const ParameterSet& parameters, QString* error) override;
    void seed(uint32_t seed) override { seed_ = seed; }

    struct ActionSource;

private:
    struct Methods;
    /** Throws RunStopped with the Python error being raised, as a call of `method`. */
    [[noreturn]] void failCall(const QString& call) const;
    /** Throws RunStopped: `call` of `method` returned the wrong thing (`why`), naming where `method` is defined. */
    [[noreturn]] void failResult(const pybind11::object& method, const QString& call, const QString& why) const;
    void releasePython();

    ParameterDescriptions descriptions_;
    ParameterSet values_;
    QString file_;
    double timeLimit_;
    uint32_t seed_ = 1;
    EnvironmentInfo environment_;
    std::unique_ptr<CallWatch> watch_;  // outlives the Python objects below; made after the interpreter
    std::shared_ptr<ActionSource> actions_;
    std::unique_ptr<Methods> methods_;
    core::Value epsilon_ = 0;
    core::Value residual_ = 0;
    long long steps_ = 0;
    /** A snapshot that failed: the runner publishes between steps and drops it, so the next act() throws it. */
    mutable QString pendingFailure_;
};

}  // namespace crawlerlab::python
