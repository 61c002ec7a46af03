// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Value iteration as a planner on a known grid world: synchronous (Jacobi)
// or in-place (Gauss-Seidel) sweeps, the Bellman residual, the span, and a
// stop reason. Policy evaluation is the same machinery with another backup.
#include "core/bellman.h"

namespace crawlerlab {
namespace core {

enum class SweepMode : uint8_t { Synchronous, InPlace };

enum class StopReason : uint8_t { None, Converged, MaxSweeps, Diverging };

const char* stopReasonName(StopReason reason);  // "running", "converged", "max-sweeps", "diverging"
const char* sweepModeName(SweepMode mode);      // "sync", "inplace"

struct SweepConfig {
    Value gamma;
    Backup backup;
    const ActionMask* policy;  ///< for Backup::GivenPolicy
};

struct SweepStats {
    Value residual;  ///< max over states of |V_k(s) - V_{k-1}(s)|
    Value span;      ///< max minus min over states of V_k(s) - V_{k-1}(s)
    Value largest;   ///< max over states of |V_k(s)|
    bool finite;     ///< false when any value became inf or NaN
};

/**
 * One sweep over every state, reading `from` and writing `to`. With
 * `from == to` the sweep is in place (each backup sees the values already
 * updated in this sweep). Plain deterministic worlds take a faster path with
 * the same results.
 */
SweepStats sweep(const GridWorld& world, const SweepConfig& config, const Value* from, Value* to);

/** The reference sweep, one backupState() per state; sweep() must equal it. */
SweepStats sweepReference(const GridWorld& world, const SweepConfig& config, const Value* from, Value* to);

struct PlannerOptions {
    Value gamma = 0.9f;
    SweepMode mode = SweepMode::Synchronous;
    Backup backup = Backup::Optimal;
    const ActionMask* policy = nullptr;
    Value theta = 1e-4f;        ///< converged when the residual falls under it
    int32_t maxSweeps = 100000;  ///< stop reason max-sweeps after this many
};

/**
 * Sweeps on demand ("next iteration") or until it stops. With gamma = 1 a
 * world with a positive cycle never converges: when the residual has not
 * improved for longer than any shortest path can take (the number of
 * states), the planner stops with StopReason::Diverging instead of looping.
 */
class ValueIterationPlanner {
public:
    /** `second` may be null for in-place sweeps; both hold rows*cols values. */
    ValueIterationPlanner(const GridWorld& world, const PlannerOptions& options, Value* first, Value* second);

    /** V = 0, no sweeps yet. */
    void reset();

    /** Changes gamma, theta, limits or mode between sweeps; values are kept. */
    void setOptions(const PlannerOptions& options);

    /** Performs one sweep; returns the stop reason, None while it should go on. */
    StopReason step();

    /** Sweeps until a stop reason; returns it. */
    StopReason run();

    const Value* values() const { return current_; }
    Value* mutableValues() { return current_; }
    int32_t sweeps() const { return sweeps_; }
    Value residual() const { return residual_; }
    Value span() const { return span_; }
    StopReason stop() const { return stop_; }
    const PlannerOptions& options() const { return options_; }

private:
    GridWorld world_;
    PlannerOptions options_;
    Value* current_;
    Value* other_;
    int32_t sweeps_;
    Value residual_;
    Value span_;
    StopReason stop_;
    Value bestResidual_;
    bool haveBaseline_;
    int32_t sweepsSinceImprovement_;
};

}  // namespace core
}  // namespace crawlerlab
