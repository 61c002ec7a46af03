// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The planner and policy evaluation for Python: sdk/planning.h's planWorld() with the CLI's options, answering with
// the JSON `crawlerlab-cli solve --json` prints (planJson), so that the module's numbers are the CLI's by
// construction. crawlerlab/planning.py turns it into arrays.
#include <QJsonDocument>

#include "bindings.h"
#include "sdk/planning.h"

namespace py = pybind11;

namespace crawlerlab::python_module {

namespace {

// The ranges crawlerlab-cli solve accepts (app/cli/solve_command.cpp), so that both refuse the same values.
core::PlannerOptions plannerOptions(double gamma, double theta, const QString& sweep, long long maxSweeps) {
    if (!(gamma >= 1e-9 && gamma <= 1)) raiseValueError(QStringLiteral("gamma: %1 is out of range [1e-09, 1]").arg(gamma));
    if (!(theta >= 0 && theta <= 1e6)) raiseValueError(QStringLiteral("theta: %1 is out of range [0, 1e+06]").arg(theta));
    if (maxSweeps < 1 || maxSweeps > 100000000)
        raiseValueError(QStringLiteral("max_sweeps: %1 is out of range [1, 100000000]").arg(maxSweeps));
    if (sweep != QLatin1String("sync") && sweep != QLatin1String("inplace"))
        raiseValueError(QStringLiteral("sweep: expected sync or inplace, got \"%1\"").arg(sweep));
    core::PlannerOptions o;
    o.gamma = static_cast<core::Value>(gamma);
    o.theta = static_cast<core::Value>(theta);
    o.maxSweeps = static_cast<int32_t>(maxSweeps);
    o.mode = sweep == QLatin1String("inplace") ? core::SweepMode::InPlace : core::SweepMode::Synchronous;
    return o;
}

}  // namespace

void bindPlanning(py::module_& m) {
    m.def(
        "plan",
        [](const QString& worldJson, double gamma, double theta, const QString& sweep, long long maxSweeps,
           const QString& backup, const std::optional<std::vector<int>>& policy) {
            const World world = worldFromJson(worldJson);
            core::PlannerOptions o = plannerOptions(gamma, theta, sweep, maxSweeps);
            std::vector<core::ActionMask> masks;
            if (backup == QLatin1String("random")) {
                o.backup = core::Backup::RandomPolicy;
            } else if (backup == QLatin1String("given")) {
                if (!policy || policy->size() != static_cast<size_t>(world.stateCount()))
                    raiseValueError(QStringLiteral("policy: expected %1 entries (rows x cols)").arg(world.stateCount()));
                for (int mask : *policy) masks.push_back(static_cast<core::ActionMask>(mask & 0xF));
                o.backup = core::Backup::GivenPolicy;
                o.policy = masks.data();
            } else if (backup != QLatin1String("optimal")) {
                raiseValueError(QStringLiteral("backup: expected optimal, random or given, got \"%1\"").arg(backup));
            }
            PlanReport report;
            {
                // A large world takes a while; other Python threads may go on meanwhile.
                const py::gil_scoped_release release;
                report = planWorld(world, o);
            }
            return QString::fromUtf8(QJsonDocument(planJson(world, report)).toJson(QJsonDocument::Compact));
        },
        py::arg("world"), py::arg("gamma"), py::arg("theta"), py::arg("sweep"), py::arg("max_sweeps"),
        py::arg("backup"), py::arg("policy") = py::none(),
        "Value iteration (backup 'optimal') or policy evaluation ('random', or 'given' action masks per state) on "
        "the world's JSON; answers with the JSON of `crawlerlab-cli solve --json`.");
}

}  // namespace crawlerlab::python_module
