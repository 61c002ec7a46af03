// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/value_iteration.h"

namespace crawlerlab {
namespace core {

const char* stopReasonName(StopReason reason) {
    switch (reason) {
    case StopReason::Converged: return "converged";
    case StopReason::MaxSweeps: return "max-sweeps";
    case StopReason::Diverging: return "diverging";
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

// The optimal backup on a world without slip, wind, jumps or cliffs, written
// row by row so that large grids run at memory speed: no outcome lists, no
// division, neighbours found by index arithmetic.
template <bool HasArrive>
SweepStats sweepPlain(const GridWorld& w, Value gamma, const Value* from, Value* to) {
    Tally tally;
    const int32_t cols = w.cols;
    const bool bounce = w.edges == EdgeRule::Bounce;
    const CellKind* cells = w.cells;
    const Value* arrive = w.arrive;
    for (int32_t r = 0; r < w.rows; ++r) {
        for (int32_t c = 0; c < cols; ++c) {
            const StateId s = r * cols + c;
            const CellKind kind = cells[s];
            if (kind == CellKind::Wall) continue;
            const Value before = from[s];
            Value best = 0;
            bool any = false;
            if (kind != CellKind::Terminal) {
                const StateId next[kActionCount] = {r > 0 ? s - cols : kNoState, r + 1 < w.rows ? s + cols : kNoState,
                                                    c > 0 ? s - 1 : kNoState, c + 1 < cols ? s + 1 : kNoState};
                const Value* reward = w.rewards + s * kActionCount;
                for (int a = 0; a < kActionCount; ++a) {
                    StateId n = next[a];
                    if (n == kNoState || cells[n] == CellKind::Wall) {
                        if (!bounce) continue;
                        n = s;
                    }
                    Value q = reward[a] + gamma * from[n];
                    if (HasArrive) q += arrive[n];
                    if (!any || q > best) best = q;
                    any = true;
                }
            }
            to[s] = best;
            tally.add(before, best);
        }
    }
    return tally.stats();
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
    if (config.backup == Backup::Optimal && w.cells && w.rewards && isPlainDeterministic(w))
        return w.arrive ? sweepPlain<true>(w, config.gamma, from, to) : sweepPlain<false>(w, config.gamma, from, to);
    return sweepReference(w, config, from, to);
}

ValueIterationPlanner::ValueIterationPlanner(const GridWorld& world, const PlannerOptions& options, Value* first,
                                             Value* second)
    : world_(world), options_(options), current_(first), other_(second) {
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
    bestResidual_ = 0;
    sweepsSinceImprovement_ = 0;
}

void ValueIterationPlanner::setOptions(const PlannerOptions& options) {
    options_ = options;
    stop_ = StopReason::None;
    sweepsSinceImprovement_ = 0;
    bestResidual_ = 0;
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

    if (!stats.finite || stats.largest > 1e30f) return stop_ = StopReason::Diverging;
    if (residual_ < options_.theta) return stop_ = StopReason::Converged;

    // Progress check: a residual that stops shrinking means either float
    // precision is exhausted (gamma < 1 is a contraction) or, with gamma = 1,
    // a cycle with nonzero gain keeps pumping value in.
    if (sweeps_ == 1 || residual_ < bestResidual_ * 0.999f) {
        bestResidual_ = residual_;
        sweepsSinceImprovement_ = 0;
    } else if (++sweepsSinceImprovement_ > stateCount(world_) + 2) {
        if (options_.gamma < 1 && residual_ <= 1e-5f * maxValue(1, stats.largest))
            return stop_ = StopReason::Converged;
        if (options_.gamma >= 1) return stop_ = StopReason::Diverging;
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
