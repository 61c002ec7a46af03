// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `tabulate`: the model of an environment as a world file. For the kinematic crawler that is the expected
// reward R(s,a) of every joint move on its surface, so the reward editor shows what the surface "feels like"
// to the robot, and students can compare it with the paper's hand-made tables (flat, rough).
#include <QCoreApplication>
#include <cmath>

#include "arguments.h"
#include "commands.h"
#include "plugin_setup.h"
#include "sdk/world_file.h"
#include "terminal_text.h"

namespace crawlerlab::cli {

int tabulateCommand(const QStringList& args) {
    const Arguments a(args, {"out"}, {});
    if (a.positional().size() != 1)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "expected exactly one WORLD, e.g. crawler:snow"));
    if (!a.has("out"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--out FILE is required (a *.world.json)"));
    PluginSetup plugins;
    const std::unique_ptr<Environment> environment = plugins.environment(a.positional()[0], 1);
    const World* model = environment->model();
    if (!model)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "%1 has no model to tabulate").arg(a.positional()[0]));
    QString error;
    // `--out -`: the world file is the whole of standard output, and the summary goes to standard error.
    const bool toStdout = a.text("out") == QLatin1String("-");
    if (toStdout)
        out(QString::fromUtf8(worldToJson(*model)));
    else if (!saveWorld(*model, a.text("out"), &error))
        throw RunFailure(error);

    int pairs = 0;
    core::Value largest = 0;
    for (core::StateId s = 0; s < model->stateCount(); ++s) {
        const core::ActionMask available = environment->availableActions(s);
        pairs += core::actionCount(available);
        for (int action = 0; action < core::kActionCount; ++action)
            if (core::hasAction(available, action))
                largest = std::max(largest, std::fabs(model->rewards[s * core::kActionCount + action]));
    }
    // A world that did not reach standard output (a full disk) was not written: main() says so, not this line.
    if (toStdout && outputError) return 1;
    (toStdout ? err : out)(QString("%1: %2 x %3 states, %4 (state, action) pairs, largest |R(s,a)| %5, written to %6\n")
                               .arg(displayText(model->name))
                               .arg(model->rows)
                               .arg(model->cols)
                               .arg(pairs)
                               .arg(largest, 0, 'f', 3)
                               .arg(toStdout ? QStringLiteral("standard output") : a.text("out")));
    return 0;
}

}  // namespace crawlerlab::cli
