// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Plain-text renderings for the terminal: the value table with policy arrows,
// and a policy cycle as a list of moves.
#include <QString>

#include "sdk/planning.h"

namespace crawlerlab::cli {

/** One line per row: V(s) and an arrow per tied greedy action; '#' walls, 'T' terminals. */
QString valueTableText(const World& world, const core::Value* values, const core::ActionMask* policy);

/** "10 steps, average reward 0.400: (1,0) right (1,1) right ..." or "no cycle ...". */
QString cycleText(const World& world, const CycleReport& cycle);

/** Loads WORLD (path, preset:NAME, or `-` for standard input); throws UsageError with the loader's message. */
World loadWorldOrThrow(const QString& pathOrPreset);

}  // namespace crawlerlab::cli
