// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Action selection: greedy with seeded tie-breaking, and epsilon-greedy with
// an optional decay schedule ("epsilon could be set to a high value at the
// beginning of the learning process and then be decreased over time", paper).
#include "core/best_actions.h"
#include "core/reward_range.h"
#include "core/rng.h"

namespace crawlerlab {
namespace core {

enum class DecayKind : uint8_t {
    Constant,     ///< epsilon(t) = start
    Exponential,  ///< epsilon(t) = max(end, start * rate^t)
    Linear        ///< from start to end over `steps` steps, then end
};

struct EpsilonSchedule {
    Value start = 0.1f;
    Value end = 0;
    DecayKind kind = DecayKind::Constant;
    Value rate = 1;     ///< per-step factor for Exponential
    int32_t steps = 0;  ///< duration for Linear

    /** Epsilon at step t (t = 0 is the first action). */
    Value at(int32_t t) const;
};

/** How an agent chooses among tied greedy actions. */
enum class TieBreak : uint8_t {
    Random,        ///< uniformly at random with the agent's seeded Rng (the default)
    FirstInOrder,  ///< the first in the order up, down, left, right: a microcontroller's `if (q > best)` loop
    /**
     * The previous action when it is among the tied best, else uniformly at random: a stroke of the arm goes on
     * while nothing speaks against it, instead of jittering back and forth among equally unknown moves.
     */
    RepeatLast
};

/**
 * The greedy action among `available` by `q`, ties broken by `tie` (by
 * default uniformly at random: the documented, seeded tie rule for agents).
 * `last` is the previous action, for TieBreak::RepeatLast (-1: none).
 * -1 when nothing is available.
 */
int greedyAction(const Value q[kActionCount], ActionMask available, Rng& rng, TieBreak tie = TieBreak::Random,
                 int last = -1);

/**
 * With probability epsilon a uniformly random available action, otherwise
 * greedyAction(). Always draws one uniform number first, so the stream of
 * random numbers does not depend on the values.
 */
int epsilonGreedyAction(const Value q[kActionCount], ActionMask available, Value epsilon, Rng& rng,
                        TieBreak tie = TieBreak::Random, int last = -1);

// ---------------------------------------------------------------------------
// Exploration rules beyond epsilon-greedy. The paper names
// counter-based exploration (Thrun 1992) as future work; VDBE (Tokic 2010)
// adapts epsilon per state. Every rule draws its random numbers from the
// caller's Rng only, so a seed fixes the action sequence.

/** Which rule an agent uses to choose its action from the action values q(s, .). */
enum class ExplorationRule : uint8_t {
    EpsilonGreedy,  ///< epsilonGreedyAction() with the agent's EpsilonSchedule (the default, as before)
    Softmax,        ///< Boltzmann: P(a) = exp(q(a)/T) / sum_b exp(q(b)/T), T from `temperature`
    Counter,        ///< counter-based: argmax_a q(a) + c / sqrt(1 + n(s,a)), n = times (s,a) was taken
    Vdbe,           ///< epsilon-greedy with a per-state epsilon adapted from value differences (Tokic 2010)
    /**
     * The counter rule in the units u of the reward range seen so far (RewardRange): argmax_a q(a) +
     * rangeBonus u / sqrt(1 + n(s,a)), and a pair not yet tried believed to pay rangeOptimism u (the online agent;
     * Q-learning starts it at rangeOptimism u / (1 - gamma)). Scale-free: rewards times k give the same actions.
     */
    RangeCounter
};

/** Parameters of the rules other than epsilon-greedy; the defaults are the ones documented in docs/performance.md. */
struct ExplorationOptions {
    ExplorationRule rule = ExplorationRule::EpsilonGreedy;
    /**
     * Softmax temperature T(t), with its own decay (the schedule's fields mean
     * the same as for epsilon). T <= 0 means greedy.
     */
    EpsilonSchedule temperature = {1.0f, 0.0f, DecayKind::Constant, 1.0f, 0};
    /** Counter rule: weight c of the count bonus c / sqrt(1 + n(s,a)). */
    Value counterBonus = 1.0f;
    /** VDBE: sigma, the inverse sensitivity of epsilon(s) to the value difference (Tokic 2010). */
    Value vdbeSigma = 1.0f;
    /** VDBE: epsilon(s) of a state never learned in (Tokic 2010 starts at 1: explore everywhere at first). */
    Value vdbeInitialEpsilon = 1.0f;
    /** Among tied greedy actions (epsilon-greedy, VDBE and the counter rules). */
    TieBreak tieBreak = TieBreak::Random;
    /** RangeCounter: the bonus c in units of the reward range seen so far (tuned, docs/performance.md). */
    Value rangeBonus = 2.0f;
    /** RangeCounter: the optimistic reward of a pair not yet tried, in the same units. */
    Value rangeOptimism = 0.1f;
};

/** The scale-free counter rule with the parameters of docs/performance.md: c 2, rho 0.1, ties RepeatLast. */
ExplorationOptions rangeCounterExploration();

/**
 * Softmax (Boltzmann) probabilities of the available actions at temperature
 * `temperature`: p[a] = exp((q[a] - m)/T) / sum_b exp((q[b] - m)/T) with m the
 * largest available q, which is the closed form exp(q/T)/sum exp(q/T) without
 * the overflow of exp(q/T) for large q/T. Unavailable actions get 0. At T <= 0
 * the tied-best actions share the probability equally (the limit T -> 0).
 * Returns false when nothing is available (all p are 0).
 */
bool softmaxProbabilities(const Value q[kActionCount], ActionMask available, Value temperature, Value p[kActionCount]);

/**
 * An action drawn from softmaxProbabilities(). Draws exactly one uniform
 * number whenever an action is available, so the random stream does not
 * depend on the values. -1 when nothing is available.
 */
int softmaxAction(const Value q[kActionCount], ActionMask available, Value temperature, Rng& rng);

/**
 * The counter rule's choice: greedyAction() on q[a] + bonus / sqrt(1 + counts[a])
 * (ties seeded as in greedyAction()). `counts` may be null: every count is 0,
 * which leaves the greedy choice. -1 when nothing is available.
 *
 * Counter-based exploration after Thrun (1992), "Efficient exploration in
 * reinforcement learning", CMU-CS-92-102: the exploration term prefers the
 * actions tried least often, added to the exploitation term q. The bonus
 * 1/sqrt(1 + n) is the shape of UCB1's confidence term (Auer, Cesa-Bianchi and
 * Fischer 2002) without its log t, so it decays with use but never turns
 * negative.
 */
int counterAction(const Value q[kActionCount], ActionMask available, const uint16_t counts[kActionCount], Value bonus,
                  Rng& rng, TieBreak tie = TieBreak::Random, int last = -1);

/**
 * The VDBE step of Tokic (2010), "Adaptive epsilon-greedy exploration in
 * reinforcement learning based on value differences", KI 2010, LNCS 6359:
 *   f = (1 - exp(-|d| / sigma)) / (1 + exp(-|d| / sigma)),
 *   epsilon' = delta * f + (1 - delta) * epsilon,   delta = 1 / |A(s)|,
 * with `valueDifference` d the change the learning step made to the value
 * (Tokic: |Q_{t+1}(s,a) - Q_t(s,a)| = |alpha * TD error|). Large value changes
 * push epsilon(s) towards 1, a settled state decays towards 0.
 * `actionsInState` <= 0 leaves epsilon unchanged.
 */
Value vdbeEpsilonUpdate(Value epsilon, Value valueDifference, Value sigma, int actionsInState);

/** Caller-owned storage some rules need; each pointer may be null when its rule is not used. */
struct ExplorationStorage {
    uint16_t* counts;     ///< Counter: states*4 visit counts n(s,a), saturating at 65535
    Value* stateEpsilon;  ///< VDBE: states epsilon(s)
};

/**
 * The rule an agent explores with, over caller-owned storage: what the
 * online value-iteration agent and Q-learning call in act() and learn().
 * With the default rule it is exactly epsilonGreedyAction() and keeps no state.
 */
class Explorer {
public:
    Explorer() : states_(0), storage_{nullptr, nullptr}, lastAction_(-1) {}

    /**
     * Attach the storage for `states` states and reset it (counts 0,
     * epsilon(s) = vdbeInitialEpsilon of `options`). Without counts the
     * counter rule is greedy; without stateEpsilon VDBE uses `epsilon` as
     * passed to choose() (a plain epsilon-greedy).
     */
    void attach(StateId states, const ExplorationStorage& storage, const ExplorationOptions& options);

    /** Counts to 0, epsilon(s) to `options.vdbeInitialEpsilon`, the reward range empty, no previous action. */
    void reset(const ExplorationOptions& options);

    /**
     * The action for state `s` with values `q` under `options.rule`. `step` is
     * the agent's step count (for the temperature schedule), `epsilon` the
     * epsilon-greedy rule's epsilon at that step. -1 when nothing is available.
     */
    int choose(const ExplorationOptions& options, StateId s, const Value q[kActionCount], ActionMask available,
               int32_t step, Value epsilon, Rng& rng) const;

    /**
     * After a learning step on (s, a): counts n(s,a) up and, for VDBE, updates
     * epsilon(s) from `valueDifference` with delta = 1/|available|.
     */
    void observe(const ExplorationOptions& options, StateId s, int action, ActionMask available, Value valueDifference);

    /**
     * The reward of a learning step, before the agent updates its tables: widens the reward range. True when
     * the range's unit changed; `unitBefore` then holds the old unit.
     */
    bool observeReward(Value reward, Value& unitBefore);

    /** The range of the rewards seen so far; its unit() is the RangeCounter rule's unit. */
    const RewardRange& rewardRange() const { return range_; }

    /** n(s,a); 0 without count storage. */
    uint16_t count(StateId s, int action) const;
    /** VDBE's epsilon(s); `fallback` without that storage. */
    Value stateEpsilon(StateId s, Value fallback) const;
    const ExplorationStorage& storage() const { return storage_; }

private:
    StateId states_;
    ExplorationStorage storage_;
    RewardRange range_;
    int lastAction_;  ///< the action of the last observe(), for TieBreak::RepeatLast
};

}  // namespace core
}  // namespace crawlerlab
