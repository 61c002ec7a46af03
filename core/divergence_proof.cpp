// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/divergence_proof.h"

namespace crawlerlab {
namespace core {

namespace {

// One float operation is off by at most half an ulp, 2^-24 of its result; a backup takes about ten. The margin
// is 64 times that bound of the terms' size, plus a floor so that all-zero values prove nothing.
const Value kRelativeMargin = 64.0f / 16777216.0f;
const Value kAbsoluteMargin = 1e-30f;
// Passes that shrink a candidate set to a closed one; a set not closed by then proves nothing (this time).
const int kClosingPasses = 16;

const uint8_t kGrows = 1, kFalls = 2, kOnPath = 4, kDone = 8;

struct Context {
    const GridWorld& w;
    Backup backup;
    const ActionMask* policy;
    const Value* values;
    const Value* previous;
    uint8_t* marks;

    Value at(StateId s) const { return previous ? (values[s] + previous[s]) * 0.5f : values[s]; }

    ActionMask actions(StateId s) const {
        ActionMask a = availableActions(w, s);
        if (backup == Backup::GivenPolicy) a &= policy[s];
        return a;
    }

    // Q(s, a) at γ = 1 from W, with the size of its terms (for the margin); false when an outcome leaves the
    // states marked `inside` (when `inside` is not 0).
    bool actionValue(StateId s, int a, uint8_t inside, Value* q, Value* size) const {
        Outcome out[kMaxOutcomes];
        const int n = transitionOutcomes(w, s, a, out);
        Value sum = 0, magnitude = 0;
        bool stays = true;
        for (int i = 0; i < n; ++i) {
            const Value v = at(out[i].next);
            sum += out[i].probability * (out[i].reward + v);
            magnitude += out[i].probability * (absValue(out[i].reward) + absValue(v));
            if (inside && !(marks[out[i].next] & inside)) stays = false;
        }
        *q = sum;
        *size = magnitude;
        return stays;
    }

    Value margin(StateId s, Value size) const { return kRelativeMargin * (absValue(at(s)) + size) + kAbsoluteMargin; }

    // Whether s belongs to the gaining (kGrows) or losing (kFalls) set, its outcomes required to stay in the
    // states marked `inside` (0 for the first, unrestricted look).
    bool qualifies(StateId s, uint8_t kind, uint8_t inside) const {
        const ActionMask acts = actions(s);
        if (acts == 0) return false;  // a terminal, a dead end, a wall: nothing grows or falls there
        const Value w0 = at(s);
        if (backup == Backup::Optimal) {
            bool any = false;
            for (int a = 0; a < kActionCount; ++a) {
                if (!hasAction(acts, a)) continue;
                Value q, size;
                const bool stays = actionValue(s, a, inside, &q, &size);
                const Value m = margin(s, size);
                if (kind == kGrows && stays && q - w0 > m) return true;       // one gaining action is enough
                if (kind == kFalls && !(stays && q - w0 < -m)) return false;  // every action must lose, inside
                any = true;
            }
            return kind == kFalls && any;
        }
        // A policy's backup: the mean over its actions, every outcome inside.
        Value sum = 0, size = 0;
        bool stays = true;
        for (int a = 0; a < kActionCount; ++a) {
            if (!hasAction(acts, a)) continue;
            Value q, s2;
            stays = actionValue(s, a, inside, &q, &s2) && stays;
            sum += q;
            size += s2;
        }
        const Value count = static_cast<Value>(actionCount(acts));
        const Value gain = sum / count - w0, m = margin(s, size / count);
        if (!stays) return false;
        return kind == kGrows ? gain > m : gain < -m;
    }

    // Proof 1 or 2: the candidates, then passes that drop every state whose transitions leave the set.
    bool closedSet(uint8_t kind) {
        const StateId n = stateCount(w);
        bool any = false;
        for (StateId s = 0; s < n; ++s) {
            const bool in = qualifies(s, kind, 0);
            marks[s] = static_cast<uint8_t>(in ? (marks[s] | kind) : (marks[s] & ~kind));
            any = any || in;
        }
        for (int pass = 0; any && pass < kClosingPasses; ++pass) {
            bool changed = false;
            any = false;
            // Alternate directions: a chain of states that leave the set one after the other goes in one pass.
            for (StateId i = 0; i < n; ++i) {
                const StateId s = (pass & 1) ? n - 1 - i : i;
                if (!(marks[s] & kind)) continue;
                if (qualifies(s, kind, kind)) {
                    any = true;
                } else {
                    marks[s] = static_cast<uint8_t>(marks[s] & ~kind);
                    changed = true;
                }
            }
            if (!changed) return any;
        }
        return false;
    }

    // The action proof 3 follows in s: the first best of W for the optimal backup, the given policy's only action.
    int policyAction(StateId s) const {
        const ActionMask acts = actions(s);
        if (acts == 0) return -1;
        if (backup != Backup::Optimal) return actionCount(acts) == 1 ? firstAction(acts) : -2;
        int best = -1;
        Value top = 0;
        for (int a = 0; a < kActionCount; ++a) {
            if (!hasAction(acts, a)) continue;
            Value q, size;
            actionValue(s, a, 0, &q, &size);
            if (best < 0 || q > top) {
                best = a;
                top = q;
            }
        }
        return best;
    }

    // Proof 3: walks the policy from every state; each cycle met is summed once.
    Divergence cycles() {
        const StateId n = stateCount(w);
        for (StateId s = 0; s < n; ++s) marks[s] = static_cast<uint8_t>(marks[s] & ~(kOnPath | kDone));
        for (StateId s = 0; s < n; ++s) {
            StateId t = s;
            while (!(marks[t] & (kOnPath | kDone))) {
                const int a = policyAction(t);
                if (a == -2) return Divergence::None;  // a policy with a choice: not a single cycle
                if (a < 0) break;                      // the path ends (a terminal, a dead end)
                marks[t] = static_cast<uint8_t>(marks[t] | kOnPath);
                t = intendedOutcome(w, t, a).next;
            }
            if (marks[t] & kOnPath) {
                // A new cycle through t: its rewards, against the rounding of summing them.
                Value sum = 0, size = 0;
                int32_t length = 0;
                StateId u = t;
                do {
                    const Outcome o = intendedOutcome(w, u, policyAction(u));
                    sum += o.reward;
                    size += absValue(o.reward);
                    ++length;
                    u = o.next;
                } while (u != t && length <= n);
                const Value m = kRelativeMargin * static_cast<Value>(length) * size + kAbsoluteMargin;
                if (sum > m) return Divergence::Grows;
                if (sum < -m && backup != Backup::Optimal) return Divergence::Falls;
            }
            for (StateId u = s; marks[u] & kOnPath;) {
                marks[u] = static_cast<uint8_t>((marks[u] & ~kOnPath) | kDone);
                const int a = policyAction(u);
                if (a < 0) break;
                u = intendedOutcome(w, u, a).next;
            }
        }
        return Divergence::None;
    }
};

}  // namespace

Divergence provenDivergence(const GridWorld& world, Backup backup, const ActionMask* policy, const Value* values,
                            const Value* previous, uint8_t* marks) {
    Context c = {world, backup, policy, values, previous, marks};
    for (StateId s = 0; s < stateCount(world); ++s) marks[s] = 0;
    if (world.slip == 0) {
        const Divergence d = c.cycles();
        if (d != Divergence::None) return d;
    }
    if (c.closedSet(kGrows)) return Divergence::Grows;
    if (c.closedSet(kFalls)) return Divergence::Falls;
    return Divergence::None;
}

}  // namespace core
}  // namespace crawlerlab
