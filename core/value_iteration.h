// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Value iteration as a planner on a known grid world: synchronous (Jacobi)
// or in-place (Gauss-Seidel) sweeps, the Bellman residual, the span, and a
// stop reason. Policy evaluation is the same machinery with another backup.
#include "core/bellman.h"
#include "core/divergence_proof.h"

namespace crawlerlab {
namespace core {

enum class SweepMode : uint8_t { Synchronous, InPlace };

enum class StopReason : uint8_t { None, Converged, MaxSweeps, Diverging, Overflow };

const char* stopReasonName(StopReason reason);  // "running", "converged", "max-sweeps", "diverging", "overflow"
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
    Value theta = 1e-4f;         ///< converged when the residual is at most this
    int32_t maxSweeps = 100000;  ///< stop reason max-sweeps after this many
};

/**
 * Sweeps on demand ("next iteration") or until it stops (docs/cli.md, "When the sweeps stop"):
 *  - converged: the residual is at most theta, or it stays within a few float ulps of the values for
 *    kStallSweeps sweeps (float precision is exhausted; at γ = 1 planWorld goes on in double precision);
 *  - diverging: at γ = 1, provenDivergence() proves that the values grow or fall without bound (checked after
 *    sweeps 1, 2, 4, 8, ... and then every 1024th);
 *  - overflow: a value is no longer finite, which says only that it left the float range (±3.4e38): a world
 *    paying -1e38 on each of four steps to its terminal has finite values that floats cannot hold;
 *  - max-sweeps.
 * A residual that stops shrinking is never taken for divergence: slow chains and float precision do that too.
 */
class ValueIterationPlanner {
public:
    /** Sweeps without improvement, at float precision, after which the values count as converged. */
    static const int32_t kStallSweeps = 64;

    /**
     * `second` may be null for in-place sweeps; both hold rows*cols values. `marks` holds rows*cols bytes of
     * scratch for the divergence proof at γ = 1; without it (null) a diverging run ends at the sweep limit.
     */
    ValueIterationPlanner(const GridWorld& world, const PlannerOptions& options, Value* first, Value* second,
                          uint8_t* marks);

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
    /** For StopReason::Diverging: whether the values grow (+1) or fall (-1) without bound; 0 otherwise. */
    int32_t divergence() const { return divergence_; }
    const PlannerOptions& options() const { return options_; }

private:
    GridWorld world_;
    PlannerOptions options_;
    Value* current_;
    Value* other_;
    uint8_t* marks_;
    int32_t divergence_;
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
