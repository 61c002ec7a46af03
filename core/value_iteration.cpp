// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/value_iteration.h"

#include "core/open_grid_sweep.h"

namespace crawlerlab {
namespace core {

const char* stopReasonName(StopReason reason) {
    switch (reason) {
    case StopReason::Converged: return "converged";
    case StopReason::MaxSweeps: return "max-sweeps";
    case StopReason::Diverging: return "diverging";
    case StopReason::Overflow: return "overflow";
    default: return "running";
    }
}

const char* sweepModeName(SweepMode mode) { return mode == SweepMode::InPlace ? "inplace" : "sync"; }

namespace {

// Accumulates residual and span over one sweep.
struct Tally {
    Value residual = 0, lowest = 0, highest = 0, largest = 0;
    bool any = false, finite = true;

    void add(Value before, Value after) {
        const Value d = after - before;
        if (!isFiniteValue(after)) finite = false;
        if (!any) {
            lowest = highest = d;
            any = true;
        }
        lowest = minValue(lowest, d);
        highest = maxValue(highest, d);
        residual = maxValue(residual, absValue(d));
        largest = maxValue(largest, absValue(after));
    }

    SweepStats stats() const {
        SweepStats s;
        s.residual = residual;
        s.span = highest - lowest;
        s.largest = largest;
        s.finite = finite;
        return s;
    }
};

// The optimal backup of one cell of a world without slip, wind, jumps or
// cliffs: neighbours by index arithmetic, no outcome lists, no division.
template <bool HasArrive>
inline void plainCell(const GridWorld& w, Value gamma, const Value* from, Value* to, int32_t r, int32_t c,
                      Tally& tally) {
    const int32_t cols = w.cols;
    const StateId s = r * cols + c;
    const CellKind kind = w.cells[s];
    if (kind == CellKind::Wall) return;
    const Value before = from[s];
    Value best = 0;
    bool any = false;
    if (kind != CellKind::Terminal) {
        const StateId next[kActionCount] = {r > 0 ? s - cols : kNoState, r + 1 < w.rows ? s + cols : kNoState,
                                            c > 0 ? s - 1 : kNoState, c + 1 < cols ? s + 1 : kNoState};
        const Value* reward = w.rewards + s * kActionCount;
        for (int a = 0; a < kActionCount; ++a) {
            StateId n = next[a];
            if (n == kNoState || w.cells[n] == CellKind::Wall) {
                if (w.edges != EdgeRule::Bounce) continue;
                n = s;
            }
            Value q = reward[a] + gamma * from[n];
            if (HasArrive) q += w.arrive[n];
            if (!any || q > best) best = q;
            any = true;
        }
    }
    to[s] = best;
    tally.add(before, best);
}

template <bool HasArrive>
SweepStats sweepPlain(const GridWorld& w, Value gamma, const Value* from, Value* to) {
    Tally tally;
    for (int32_t r = 0; r < w.rows; ++r)
        for (int32_t c = 0; c < w.cols; ++c) plainCell<HasArrive>(w, gamma, from, to, r, c, tally);
    return tally.stats();
}

// A synchronous sweep of an open grid: border cells one by one, the interior
// rows by the vectorised loop of open_grid_sweep.cpp, the tallies merged.
SweepStats sweepOpen(const GridWorld& w, Value gamma, const Value* from, Value* to) {
    Tally border;
    detail::InteriorTally inner;
    const int32_t rows = w.rows, cols = w.cols;
    for (int32_t c = 0; c < cols; ++c) plainCell<false>(w, gamma, from, to, 0, c, border);
    for (int32_t r = 1; r < rows - 1; ++r) {
        const StateId s = r * cols;
        plainCell<false>(w, gamma, from, to, r, 0, border);
        detail::sweepInteriorRow(w.rewards + s * kActionCount, from + s, to + s, cols, gamma, inner);
        plainCell<false>(w, gamma, from, to, r, cols - 1, border);
    }
    for (int32_t c = 0; c < cols; ++c) plainCell<false>(w, gamma, from, to, rows - 1, c, border);
    SweepStats stats = border.stats();
    if (!inner.any) return stats;
    Value lowest, highest, largest;
    detail::interiorExtremes(inner, &lowest, &highest, &largest);
    lowest = minValue(lowest, border.lowest);
    highest = maxValue(highest, border.highest);
    stats.residual = maxValue(border.residual, maxValue(highest, -lowest));
    stats.span = highest - lowest;
    stats.largest = maxValue(border.largest, largest);
    stats.finite = border.finite && isFiniteValue(largest);
    return stats;
}

enum class Shape : uint8_t { General, Plain, Open };

// One pass over the cells decides which sweep fits: Open (no walls,
// terminals, arrivals), Plain (deterministic, no cliffs) or General.
Shape shapeOf(const GridWorld& w) {
    if (!w.cells || !w.rewards || w.slip != 0 || w.jumpCount != 0) return Shape::General;
    if (w.wind)
        for (int32_t c = 0; c < w.cols; ++c)
            if (w.wind[c] != 0) return Shape::General;
    // No early exit and byte-wide flags: the compiler vectorises this scan,
    // which matters because it runs before every sweep of a large grid.
    const uint8_t* kinds = reinterpret_cast<const uint8_t*>(w.cells);
    uint8_t cliff = 0, blocked = 0;
    for (StateId s = 0; s < stateCount(w); ++s) {
        const uint8_t k = kinds[s];
        cliff |= static_cast<uint8_t>(k == static_cast<uint8_t>(CellKind::Cliff));
        blocked |= static_cast<uint8_t>((k == static_cast<uint8_t>(CellKind::Wall)) |
                                        (k == static_cast<uint8_t>(CellKind::Terminal)));
    }
    if (cliff) return Shape::General;
    const bool open = !blocked && w.arrive == nullptr && w.rows >= 3 && w.cols >= 3;
    return open ? Shape::Open : Shape::Plain;
}

}  // namespace

SweepStats sweepReference(const GridWorld& w, const SweepConfig& config, const Value* from, Value* to) {
    Tally tally;
    for (StateId s = 0; s < stateCount(w); ++s) {
        if (isWall(w, s)) continue;
        const Value before = from[s];
        const Value after = backupState(w, from, config.gamma, config.backup, config.policy, s);
        to[s] = after;
        tally.add(before, after);
    }
    return tally.stats();
}

SweepStats sweep(const GridWorld& w, const SweepConfig& config, const Value* from, Value* to) {
    if (config.backup != Backup::Optimal) return sweepReference(w, config, from, to);
    switch (shapeOf(w)) {
    case Shape::Open:
        // In place, each cell reads its left neighbour written just before: a serial chain, so only
        // synchronous sweeps take the vectorised interior.
        if (from != to) return sweepOpen(w, config.gamma, from, to);
        return sweepPlain<false>(w, config.gamma, from, to);
    case Shape::Plain:
        return w.arrive ? sweepPlain<true>(w, config.gamma, from, to) : sweepPlain<false>(w, config.gamma, from, to);
    default: return sweepReference(w, config, from, to);
    }
}

ValueIterationPlanner::ValueIterationPlanner(const GridWorld& world, const PlannerOptions& options, Value* first,
                                             Value* second, uint8_t* marks)
    : world_(world), options_(options), current_(first), other_(second), marks_(marks), divergence_(0) {
    reset();
}

void ValueIterationPlanner::reset() {
    for (StateId s = 0; s < stateCount(world_); ++s) current_[s] = 0;
    if (other_)
        for (StateId s = 0; s < stateCount(world_); ++s) other_[s] = 0;
    sweeps_ = 0;
    residual_ = 0;
    span_ = 0;
    stop_ = StopReason::None;
    divergence_ = 0;
    bestResidual_ = 0;
    haveBaseline_ = false;
    sweepsSinceImprovement_ = 0;
}

void ValueIterationPlanner::setOptions(const PlannerOptions& options) {
    options_ = options;
    stop_ = StopReason::None;
    // New options make a new problem: progress is measured afresh from the next sweep.
    sweepsSinceImprovement_ = 0;
    haveBaseline_ = false;
}

StopReason ValueIterationPlanner::step() {
    SweepConfig config;
    config.gamma = options_.gamma;
    config.backup = options_.backup;
    config.policy = options_.policy;
    const bool inPlace = options_.mode == SweepMode::InPlace || other_ == nullptr;
    SweepStats stats;
    if (inPlace) {
        stats = sweep(world_, config, current_, current_);
    } else {
        // Walls are skipped by the sweep, so keep the other buffer's walls at 0 too.
        stats = sweep(world_, config, current_, other_);
        Value* t = current_;
        current_ = other_;
        other_ = t;
    }
    ++sweeps_;
    residual_ = stats.residual;
    span_ = stats.span;

    // Overflow: at γ < 1 only rewards near the float range get there (V is at most max|r| / (1 - γ)).
    if (!stats.finite) {
        divergence_ = 0;
        return stop_ = StopReason::Overflow;
    }
    if (residual_ <= options_.theta) return stop_ = StopReason::Converged;

    // At γ = 1 only a proof stops the run as diverging (core/divergence_proof.h); it costs a few sweeps, so it is
    // looked for after sweeps 1, 2, 4, ... and then every 1024th: at most twice as many sweeps as needed.
    if (options_.gamma >= 1 && marks_ && ((sweeps_ & (sweeps_ - 1)) == 0 || (sweeps_ & 1023) == 0)) {
        const Value* previous = inPlace ? nullptr : other_;
        const Divergence d = provenDivergence(world_, options_.backup, options_.policy, current_, previous, marks_);
        if (d != Divergence::None) {
            divergence_ = d == Divergence::Grows ? 1 : -1;
            return stop_ = StopReason::Diverging;
        }
    }

    // Float precision: the residual stays within a few ulps of the largest value (2^-23 relative) and no longer
    // shrinks; more sweeps would only move values by their rounding.
    if (!haveBaseline_ || residual_ < bestResidual_ * 0.999f) {
        bestResidual_ = residual_;
        haveBaseline_ = true;
        sweepsSinceImprovement_ = 0;
    } else if (++sweepsSinceImprovement_ >= kStallSweeps &&
               residual_ <= 8.0f / 8388608.0f * maxValue(1, stats.largest)) {
        return stop_ = StopReason::Converged;
    }
    if (sweeps_ >= options_.maxSweeps) return stop_ = StopReason::MaxSweeps;
    return stop_ = StopReason::None;
}

StopReason ValueIterationPlanner::run() {
    while (step() == StopReason::None) {
    }
    return stop_;
}

}  // namespace core
}  // namespace crawlerlab
