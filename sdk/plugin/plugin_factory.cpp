// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/plugin/plugin_factory.h"

#include <QCoreApplication>
#include <exception>

#include "sdk/plugin/plugin_call_board.h"
#include "sdk/world.h"

namespace crawlerlab {

namespace {
// What the exception being handled says; called only inside a catch block.
QString thrown(const QString& who, const char* function) {
    try {
        throw;
    } catch (const std::exception& e) {
        return QCoreApplication::translate("PluginFactory", "%1 threw an exception in %2(): %3")
            .arg(who, QLatin1String(function), QString::fromLocal8Bit(e.what()));
    } catch (...) {
        return QCoreApplication::translate("PluginFactory", "%1 threw an unknown exception in %2()")
            .arg(who, QLatin1String(function));
    }
}

void setError(QString* error, const QString& text) {
    if (error) *error = text;
}
}  // namespace

QString modelMismatch(const World& w, int rows, int cols) {
    const size_t states = static_cast<size_t>(w.rows > 0 && w.cols > 0 ? w.rows * w.cols : 0);
    if (w.rows != rows || w.cols != cols)
        return QCoreApplication::translate("PluginFactory", "its model is %1 x %2, its grid %3 x %4")
            .arg(w.rows)
            .arg(w.cols)
            .arg(rows)
            .arg(cols);
    if (w.cells.size() != states || w.rewards.size() != states * core::kActionCount ||
        (!w.arrive.empty() && w.arrive.size() != states) ||
        (!w.wind.empty() && w.wind.size() != static_cast<size_t>(w.cols)))
        return QCoreApplication::translate("PluginFactory", "its model's tables do not match its %1 x %2 grid")
            .arg(rows)
            .arg(cols);
    if (w.start < 0 || static_cast<size_t>(w.start) >= states)
        return QCoreApplication::translate("PluginFactory", "its model's start is off its grid");
    for (const core::Jump& j : w.jumps)
        if (j.from < 0 || j.to < 0 || static_cast<size_t>(j.from) >= states || static_cast<size_t>(j.to) >= states)
            return QCoreApplication::translate("PluginFactory", "its model has a jump off its grid");
    return QString();
}

std::unique_ptr<Agent> createAgent(const AgentPlugin& plugin, const QString& id, const ParameterSet& parameters,
                                   uint32_t seed, QString* error) {
    const QString who = QCoreApplication::translate("PluginFactory", "the algorithm plugin %1").arg(id);
    const char* call = "create";
    plugin_calls::CallMarks marks;  // a crash in these calls names the plugin (plugin_call_board.h)
    marks.setNames(id, QString());
    const plugin_calls::LeaveAtEnd leave(marks);
    const auto calling = [&](const char* function) {
        call = function;
        marks.enter(plugin_calls::Callee::Agent, function, plugin_calls::Phase::Start, 0);
    };
    try {
        calling("create");
        std::unique_ptr<Agent> agent = plugin.create(parameters, error);
        if (!agent) return nullptr;
        calling("seed");
        agent->seed(seed);
        return agent;
    } catch (...) {
        setError(error, thrown(who, call));
        return nullptr;
    }
}

std::unique_ptr<Environment> createEnvironment(const EnvironmentPlugin& plugin, const QString& id,
                                               const ParameterSet& parameters, uint32_t seed, QString* error) {
    const QString who = QCoreApplication::translate("PluginFactory", "the environment plugin %1").arg(id);
    const char* call = "create";
    plugin_calls::CallMarks marks;
    marks.setNames(QString(), id);
    const plugin_calls::LeaveAtEnd leave(marks);
    const auto calling = [&](const char* function) {
        call = function;
        marks.enter(plugin_calls::Callee::Environment, function, plugin_calls::Phase::Start, 0);
    };
    try {
        calling("create");
        std::unique_ptr<Environment> environment = plugin.create(parameters, error);
        if (!environment) return nullptr;
        calling("seed");
        environment->seed(seed);
        calling("rows");
        const int rows = environment->rows();
        calling("cols");
        const int cols = environment->cols();
        if (rows <= 0 || cols <= 0 || static_cast<long long>(rows) * cols > (1 << 26)) {
            setError(error, QCoreApplication::translate("PluginFactory", "%1 made a grid of %2 x %3 states")
                                .arg(who)
                                .arg(rows)
                                .arg(cols));
            return nullptr;
        }
        calling("model");
        if (const World* model = environment->model()) {
            const QString mismatch = modelMismatch(*model, rows, cols);
            if (!mismatch.isEmpty()) {
                setError(error, QCoreApplication::translate("PluginFactory",
                                                            "%1 made an environment that does not fit together: %2")
                                    .arg(who, mismatch));
                return nullptr;
            }
        }
        return environment;
    } catch (...) {
        setError(error, thrown(who, call));
        return nullptr;
    }
}

}  // namespace crawlerlab
