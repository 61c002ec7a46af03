// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "python_agent.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cmath>

#include "core/best_actions.h"
#include "python_error.h"
#include "python_interpreter.h"
#include "python_script.h"
#include "python_values.h"
#include "script_parameters.h"
#include "sdk/plugin/run_stopped.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::python {

namespace {
// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(PythonAgent)
};
}  // namespace

namespace py = pybind11;

/** What info.actions(state) reads; cleared when the agent lets go, so a kept `info` cannot reach a dead one. */
struct PythonAgent::ActionSource {
    std::function<core::ActionMask(core::StateId)> actions;
    int states = 0;
};

/** The Python object and its bound methods, looked up once per reset() rather than at every step. */
struct PythonAgent::Methods {
    py::object agent, act, learn, endEpisode, q, values, policy;
    py::object epsilonName;
    bool hasEpsilon = false;
};

namespace {

const char* const kCapsule = "crawlerlab.python.ActionSource";

void deleteSource(PyObject* capsule) {
    delete static_cast<std::shared_ptr<PythonAgent::ActionSource>*>(PyCapsule_GetPointer(capsule, kCapsule));
}

// info.actions(state): a plain C function (METH_O) rather than a pybind11 one, since a tabular agent calls it
// once or twice per step.
PyObject* availableActions(PyObject* capsule, PyObject* argument) {
    const auto& source =
        *static_cast<std::shared_ptr<PythonAgent::ActionSource>*>(PyCapsule_GetPointer(capsule, kCapsule));
    if (PyBool_Check(argument) || !PyIndex_Check(argument))
        return PyErr_Format(PyExc_TypeError, "info.actions(state): the state must be an int, not %s",
                            Py_TYPE(argument)->tp_name);
    const long state = PyLong_AsLong(argument);
    if (state == -1 && PyErr_Occurred()) return nullptr;
    if (!source->actions)
        return PyErr_Format(PyExc_RuntimeError, "info.actions(): the run this info belonged to has ended");
    if (state < 0 || state >= source->states)
        return PyErr_Format(PyExc_IndexError, "info.actions(%ld): no such state (the states are 0 to %d)", state,
                            source->states - 1);
    const core::ActionMask mask = source->actions(static_cast<core::StateId>(state));
    PyObject* list = PyList_New(core::actionCount(mask));
    if (!list) return nullptr;
    Py_ssize_t i = 0;
    for (int a = 0; a < core::kActionCount; ++a)
        if (core::hasAction(mask, a)) PyList_SET_ITEM(list, i++, PyLong_FromLong(a));
    return list;
}

PyMethodDef kActionsMethod = {"actions", availableActions, METH_O,
                              "actions(state) -> the list of actions available in state (0 up, 1 down, 2 left, "
                              "3 right); empty in a terminal or a dead end"};

QString fileName(const QString& file) {
    return QFileInfo(file).fileName();
}

// "my_agent.py, line 12": where `method` is defined. A wrong result has no traceback, and the method's def is
// where the student looks; a method without Python code (a builtin) gives the agent's file only.
QString definedAt(PyObject* method, const QString& file) {
    QString where = fileName(file);
    if (PyObject* code = PyObject_GetAttrString(method, "__code__")) {
        PyObject* path = PyObject_GetAttrString(code, "co_filename");
        PyObject* line = PyObject_GetAttrString(code, "co_firstlineno");
        const char* utf8 = path && PyUnicode_Check(path) ? PyUnicode_AsUTF8(path) : nullptr;
        const long number = line ? PyLong_AsLong(line) : 0;
        if (utf8 && number > 0)
            where = QStringLiteral("%1, line %2").arg(fileName(QString::fromUtf8(utf8))).arg(number);
        Py_XDECREF(path);
        Py_XDECREF(line);
        Py_DECREF(code);
    }
    if (PyErr_Occurred()) PyErr_Clear();
    return where;
}

}  // namespace

PythonAgent::PythonAgent(ParameterDescriptions descriptions, ParameterSet values)
    : descriptions_(std::move(descriptions)), values_(std::move(values)) {
    file_ = values_.value(QLatin1String(scriptFileKey())).toString();
    timeLimit_ = values_.value(QStringLiteral("time_limit"), 10.0).toDouble();
}

PythonAgent::~PythonAgent() {
    releasePython();
}

void PythonAgent::releasePython() {
    if (actions_) actions_->actions = nullptr;
    actions_.reset();
    // In a Python process that is shutting down, the interpreter may be gone; its objects went with it.
    if (methods_ && Py_IsInitialized()) {
        const GilLock gil;
        methods_.reset();
    } else {
        (void)methods_.release();  // nothing can free them any more
    }
}

bool PythonAgent::reset(const EnvironmentInfo& environment, QString* error) {
    const auto failWith = [error](const QString& message) {
        if (error) *error = message;
        return false;
    };
    if (file_.isEmpty())
        return failWith(
            Text::tr("the python plugin has no file: name the agent's .py file (the parameter "
                     "'file', or --algorithm my_agent.py)"));
    if (!ensureInterpreter(error)) return false;
    if (!watch_ || watch_->limitSeconds() != timeLimit_) watch_ = std::make_unique<CallWatch>(timeLimit_);
    releasePython();
    environment_ = environment;
    pendingFailure_.clear();
    steps_ = 0;
    residual_ = epsilon_ = 0;

    const GilLock gil;
    std::optional<PythonScript> script = PythonScript::load(file_, *watch_, error);
    if (!script) return false;
    // The file may have changed since create(): its own parameters are the ones it describes now, with the
    // values given for those that it still has.
    ParameterDescriptions descriptions;
    ParameterSet given;
    for (const ParameterDescription& d : descriptions_) {
        const bool own = d.key == QLatin1String(scriptFileKey()) || d.key == QLatin1String("time_limit");
        if (own) descriptions << d;
    }
    for (const ParameterDescription& d : script->parameters) {
        descriptions << d;
        if (values_.contains(d.key)) given.insert(d.key, values_.value(d.key));
    }
    QString why;
    const std::optional<ParameterSet> resolved = resolveParameters(script->parameters, given, &why);
    if (!resolved) return failWith(QStringLiteral("%1: %2").arg(fileName(file_), why));
    for (auto it = resolved->cbegin(); it != resolved->cend(); ++it) values_.insert(it.key(), it.value());
    descriptions_ = descriptions;

    auto methods = std::make_unique<Methods>();
    try {
        actions_ = std::make_shared<ActionSource>();
        actions_->actions = environment.availableActions;
        actions_->states = environment.stateCount();
        const py::object capsule = py::reinterpret_steal<py::object>(
            PyCapsule_New(new std::shared_ptr<ActionSource>(actions_), kCapsule, deleteSource));
        const py::object actions = py::reinterpret_steal<py::object>(PyCFunction_New(&kActionsMethod, capsule.ptr()));
        if (!actions) throw py::error_already_set();
        const py::object info = py::module_::import("types").attr("SimpleNamespace")(
            py::arg("rows") = environment.rows, py::arg("cols") = environment.cols,
            py::arg("states") = environment.stateCount(), py::arg("seed") = seed_, py::arg("actions") = actions);
        // For agents that use the random module itself; info.seed is the one to build a random.Random from.
        py::module_::import("random").attr("seed")(seed_);
        {
            const WatchedCall call(*watch_);
            methods->agent = script->agentClass(info, **scriptKeywordArguments(script->parameters, values_));
        }
        const py::object& agent = methods->agent;
        methods->act = agent.attr("act");
        methods->learn = agent.attr("learn");
        for (auto [name, slot] : {std::pair{"end_episode", &methods->endEpisode}, std::pair{"q", &methods->q},
                                  std::pair{"values", &methods->values}, std::pair{"policy", &methods->policy}})
            if (py::hasattr(agent, name)) *slot = agent.attr(name);
        methods->epsilonName = py::str("epsilon");
        methods->hasEpsilon = py::hasattr(agent, "epsilon");
    } catch (py::error_already_set& e) {
        const bool timedOut = CallWatch::isTimeLimitError(e.type().ptr());
        const QString described = describePythonError(e, file_);
        return failWith(timedOut ? Text::tr("%1: Agent(info, ...) did not return within %2 s: %3")
                                       .arg(fileName(file_))
                                       .arg(timeLimit_)
                                       .arg(described)
                                 : described);
    }
    methods_ = std::move(methods);
    return true;
}

void PythonAgent::failCall(const QString& call) const {
    const bool timedOut = CallWatch::isTimeLimitError(PyErr_Occurred());
    const QString described = takePythonError(file_);
    if (timedOut)
        throw RunStopped(Text::tr("%1: %2 did not return within %3 s (the python plugin's time_limit); it "
                                  "was stopped at %4")
                             .arg(fileName(file_), call)
                             .arg(timeLimit_)
                             .arg(described)
                             .toUtf8()
                             .constData());
    throw RunStopped(described.toUtf8().constData());
}

void PythonAgent::failResult(const py::object& method, const QString& call, const QString& why) const {
    throw RunStopped(QStringLiteral("%1: %2 %3").arg(definedAt(method.ptr(), file_), call, why).toUtf8().constData());
}

int PythonAgent::act(core::StateId state) {
    if (!methods_) throw RunStopped("the Python agent was not reset");
    const GilLock gil;
    if (!pendingFailure_.isEmpty()) throw RunStopped(pendingFailure_.toUtf8().constData());
    PyObject* result;
    {
        const WatchedCall call(*watch_);
        PyObject* argument = PyLong_FromLong(state);
        result = PyObject_CallOneArg(methods_->act.ptr(), argument);
        Py_DECREF(argument);
    }
    if (!result) failCall(QStringLiteral("Agent.act(%1)").arg(state));
    QString why;
    const std::optional<int> action = actionFrom(result, &why);
    Py_DECREF(result);
    if (!action) failResult(methods_->act, QStringLiteral("Agent.act(%1)").arg(state), why);
    return *action;
}

void PythonAgent::learn(const Transition& t) {
    if (!methods_) throw RunStopped("the Python agent was not reset");
    const GilLock gil;
    PyObject* result;
    {
        const WatchedCall call(*watch_);
        PyObject* arguments[] = {PyLong_FromLong(t.state), PyLong_FromLong(t.action), PyFloat_FromDouble(t.reward),
                                 PyLong_FromLong(t.next), PyBool_FromLong(t.terminal)};
        result = PyObject_Vectorcall(methods_->learn.ptr(), arguments, 5, nullptr);
        for (PyObject* a : arguments) Py_DECREF(a);
    }
    const auto call = [&] {
        return QStringLiteral("Agent.learn(%1, %2, %3, %4, %5)")
            .arg(t.state)
            .arg(t.action)
            .arg(t.reward)
            .arg(t.next)
            .arg(t.terminal ? "True" : "False");
    };
    if (!result) failCall(call());
    QString why;
    const std::optional<double> residual = residualFrom(result, &why);
    Py_DECREF(result);
    if (!residual) failResult(methods_->learn, call(), why);
    residual_ = static_cast<core::Value>(*residual);
    ++steps_;
    // Read here, in the GIL this call already holds, rather than in stepInfo() right after.
    if (methods_->hasEpsilon) {
        PyObject* epsilon = PyObject_GetAttr(methods_->agent.ptr(), methods_->epsilonName.ptr());
        const double e = epsilon ? PyFloat_AsDouble(epsilon) : 0;
        Py_XDECREF(epsilon);
        if (PyErr_Occurred()) PyErr_Clear();  // not a number: no ε to chart
        epsilon_ = static_cast<core::Value>(std::isfinite(e) ? e : 0);
    }
}

void PythonAgent::endEpisode() {
    if (!methods_ || !methods_->endEpisode) return;
    const GilLock gil;
    PyObject* result;
    {
        const WatchedCall call(*watch_);
        result = PyObject_CallNoArgs(methods_->endEpisode.ptr());
    }
    if (!result) failCall(QStringLiteral("Agent.end_episode()"));
    Py_DECREF(result);
}

StepInfo PythonAgent::stepInfo() const {
    StepInfo info;
    info.epsilon = epsilon_;
    info.residual = residual_;
    return info;
}

AgentSnapshot PythonAgent::snapshot() const {
    AgentSnapshot s;
    const int states = environment_.stateCount();
    s.values.assign(static_cast<size_t>(states), 0);
    s.policy.assign(static_cast<size_t>(states), 0);
    s.epsilon = epsilon_;
    s.bellmanResidual = residual_;
    s.steps = steps_;
    if (!methods_) return s;
    const GilLock gil;
    // Calls `method` and converts its result; on failure remembers why and returns false.
    const auto take = [&](const py::object& method, const char* name, auto convert) -> bool {
        PyObject* result;
        {
            const WatchedCall call(*watch_);
            result = PyObject_CallNoArgs(method.ptr());
        }
        if (!result) {
            pendingFailure_ = takePythonError(file_);
            return false;
        }
        QString why;
        const bool ok = convert(result, &why);
        Py_DECREF(result);
        if (!ok)
            pendingFailure_ =
                QStringLiteral("%1: Agent.%2() %3").arg(definedAt(method.ptr(), file_), QLatin1String(name), why);
        return ok;
    };
    const size_t n = static_cast<size_t>(states);
    std::vector<core::Value> q, values;
    std::vector<core::ActionMask> policy;
    bool ok = true;
    if (methods_->q)
        ok = take(methods_->q, "q", [&](PyObject* r, QString* why) {
            auto numbers = numbersFrom(r, n * core::kActionCount, 3, why);
            if (numbers) q = std::move(*numbers);
            return bool(numbers);
        });
    if (ok && methods_->values)
        ok = take(methods_->values, "values", [&](PyObject* r, QString* why) {
            auto numbers = numbersFrom(r, n, 2, why);
            if (numbers) values = std::move(*numbers);
            return bool(numbers);
        });
    if (ok && methods_->policy)
        ok = take(methods_->policy, "policy", [&](PyObject* r, QString* why) {
            auto masks = policyFrom(r, n, why);
            if (masks) policy = std::move(*masks);
            return bool(masks);
        });
    // The runner reports a failed final snapshot; a failed one between steps shows at the next act().
    if (!ok) throw RunStopped(pendingFailure_.toUtf8().constData());
    // Without values() or policy(), both come from Q with the one tie rule (core/best_actions.h).
    for (core::StateId state = 0; state < states && !q.empty(); ++state) {
        const core::Value* qs = &q[static_cast<size_t>(state) * core::kActionCount];
        const core::ActionMask best = core::bestActions(qs, environment_.availableActions(state));
        if (policy.empty()) s.policy[state] = best;
        if (values.empty()) s.values[state] = best ? qs[core::firstAction(best)] : 0;
    }
    if (!values.empty()) s.values = std::move(values);
    if (!policy.empty()) {
        // A student's policy() that keeps ties over all four actions (argmax over Q) names the walls' and the
        // terminals' actions too: those are left out here rather than refused by the run's check.
        for (core::StateId state = 0; state < states; ++state)
            policy[static_cast<size_t>(state)] &= environment_.availableActions(state);
        s.policy = std::move(policy);
    }
    s.q = std::move(q);
    return s;
}

bool PythonAgent::setParameters(const ParameterSet& parameters, QString* error) {
    const std::optional<ParameterSet> resolved = resolveParameters(descriptions_, parameters, error);
    if (!resolved) return false;
    const ParameterSet before = values_;
    values_ = *resolved;
    // The file and the time limit take effect at the next reset(); the script's own parameters at once, as the
    // attribute of the same name, when the agent has one (self.epsilon).
    file_ = values_.value(QLatin1String(scriptFileKey())).toString();
    timeLimit_ = values_.value(QStringLiteral("time_limit")).toDouble();
    if (!methods_ || !Py_IsInitialized()) return true;
    const GilLock gil;
    try {
        for (const ParameterDescription& d : descriptions_) {
            if (d.key == QLatin1String(scriptFileKey()) || d.key == QLatin1String("time_limit")) continue;
            if (before.value(d.key) == values_.value(d.key)) continue;
            const py::str name(d.key.toStdString());
            if (py::hasattr(methods_->agent, name))
                py::setattr(methods_->agent, name, pythonValue(d, values_.value(d.key)));
        }
    } catch (py::error_already_set& e) {
        if (error) *error = describePythonError(e, file_);
        return false;
    }
    return true;
}

}  // namespace crawlerlab::python
