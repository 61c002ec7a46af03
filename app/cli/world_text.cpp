// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "world_text.h"

#include <QFile>
#include <cstdio>

#include "arguments.h"
#include "sdk/world_file.h"

namespace crawlerlab::cli {

using namespace core;

namespace {
QString arrows(ActionMask mask) {
    static const char* const kArrows[kActionCount] = {"↑", "↓", "←", "→"};
    QString s;
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(mask, a)) s += QString::fromUtf8(kArrows[a]);
    return s;
}
}  // namespace

QString valueTableText(const World& world, const Value* values, const ActionMask* policy) {
    QString text;
    for (int r = 0; r < world.rows; ++r) {
        for (int c = 0; c < world.cols; ++c) {
            const StateId s = world.stateAt(r, c);
            QString cell;
            if (world.cells[s] == CellKind::Wall)
                cell = "####";
            else if (world.cells[s] == CellKind::Terminal)
                cell = QString("%1 T").arg(values[s], 7, 'f', 2);
            else
                cell = QString("%1 %2").arg(values[s], 7, 'f', 2).arg(arrows(policy[s]), -4);
            text += QString("%1 ").arg(cell, -12);
        }
        text += '\n';
    }
    return text;
}

QString cycleText(const World& world, const CycleReport& cycle) {
    if (!cycle.cycle.found) return "no cycle from the start (the greedy path ends in a terminal or dead end)";
    QString moves;
    for (size_t i = 0; i < cycle.states.size(); ++i)
        moves += QString(" (%1,%2) %3")
                     .arg(cycle.states[i] / world.cols)
                     .arg(cycle.states[i] % world.cols)
                     .arg(actionName(cycle.actions[i]));
    return QString("%1 steps, average reward %2:%3")
        .arg(cycle.cycle.length)
        .arg(cycle.cycle.averageReward, 0, 'f', 4)
        .arg(moves);
}

World loadWorldOrThrow(const QString& pathOrPreset) {
    QString error;
    std::optional<World> world;
    if (pathOrPreset == QLatin1String("-")) {
        // `-`: the world file on standard input, so that a pipe can feed it; messages name "stdin".
        QFile in;
        if (!in.open(stdin, QIODevice::ReadOnly)) throw UsageError(QStringLiteral("-: cannot read standard input"));
        world = parseWorld(in.readAll(), QStringLiteral("stdin"), &error);
    } else {
        world = loadWorld(pathOrPreset, &error);
    }
    if (!world) throw UsageError(error);
    return *world;
}

}  // namespace crawlerlab::cli
