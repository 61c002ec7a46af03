// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/random_world.h"

#include <QCoreApplication>
#include <vector>

#include "core/rng.h"

namespace crawlerlab {

namespace {
const int kMaxSide = 64;  // a planner solves it in milliseconds, a learner in a test's time limit
}

QString randomWorldProblem(const RandomWorldSpec& spec) {
    if (spec.rows < 1 || spec.rows > kMaxSide || spec.cols < 1 || spec.cols > kMaxSide)
        return QCoreApplication::translate("RandomWorld", "the size must be 1 to %1 rows and columns, got %2x%3")
            .arg(kMaxSide)
            .arg(spec.rows)
            .arg(spec.cols);
    if (!(spec.slip >= 0 && spec.slip <= 1))
        return QCoreApplication::translate("RandomWorld", "the slip must be from 0 to 1, got %1").arg(spec.slip);
    if (spec.walls < 0 || spec.terminals < 0 || spec.cliffs < 0)
        return QCoreApplication::translate("RandomWorld",
                                           "the numbers of walls, terminals and cliffs cannot be negative");
    const long long special = static_cast<long long>(spec.walls) + spec.terminals + spec.cliffs;
    if (special > static_cast<long long>(spec.rows) * spec.cols - 1)
        return QCoreApplication::translate("RandomWorld",
                                           "%1 walls, terminals and cliffs do not fit beside the start on %2x%3 cells")
            .arg(special)
            .arg(spec.rows)
            .arg(spec.cols);
    return QString();
}

World randomWorld(const RandomWorldSpec& spec) {
    World w = World::blank(spec.rows, spec.cols);
    w.name = QStringLiteral("random world %1").arg(spec.seed);  // the same in every language
    w.slip = spec.slip;
    w.arrive.assign(static_cast<size_t>(w.stateCount()), 0);
    for (core::Value& r : w.rewards) r = spec.stepReward;

    // A Fisher-Yates shuffle of the cells drawn from the seed: the first is the start, then the terminals, the
    // walls and the cliffs, so that every cell is equally likely for each and no two share a cell.
    core::Rng rng(spec.seed);
    std::vector<core::StateId> cells(static_cast<size_t>(w.stateCount()));
    for (size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<core::StateId>(i);
    for (size_t i = cells.size() - 1; i > 0; --i) std::swap(cells[i], cells[rng.below(static_cast<uint32_t>(i + 1))]);

    size_t next = 0;
    w.start = cells[next++];
    w.cells[static_cast<size_t>(w.start)] = core::CellKind::Start;
    const auto place = [&](int count, core::CellKind kind, core::Value arrive) {
        for (int i = 0; i < count; ++i) {
            const core::StateId s = cells[next++];
            w.cells[static_cast<size_t>(s)] = kind;
            w.arrive[static_cast<size_t>(s)] = arrive;
        }
    };
    place(spec.terminals, core::CellKind::Terminal, spec.goalReward);
    place(spec.walls, core::CellKind::Wall, 0);
    place(spec.cliffs, core::CellKind::Cliff, spec.cliffReward);
    return w;
}

QString randomWorldText(const RandomWorldSpec& spec) {
    return QCoreApplication::translate("RandomWorld",
                                       "random world, seed %1: %2x%3, slip %4, walls %5, terminals %6, cliffs %7")
        .arg(spec.seed)
        .arg(spec.rows)
        .arg(spec.cols)
        .arg(spec.slip)
        .arg(spec.walls)
        .arg(spec.terminals)
        .arg(spec.cliffs);
}

}  // namespace crawlerlab
