// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/grid_world.h"

namespace crawlerlab {
namespace core {

WorldError validateWorld(const GridWorld& w) {
    if (w.rows < 1 || w.cols < 1 || w.rows > 4096 || w.cols > 4096) return WorldError::BadSize;
    const StateId n = stateCount(w);
    if (w.start < 0 || w.start >= n) return WorldError::BadStart;
    if (isWall(w, w.start)) return WorldError::StartIsWall;
    if (!(w.slip >= 0 && w.slip <= 1)) return WorldError::BadSlip;
    for (int32_t i = 0; i < w.jumpCount; ++i) {
        const Jump& j = w.jumps[i];
        if (j.from < 0 || j.from >= n || j.to < 0 || j.to >= n) return WorldError::BadJump;
        if (isWall(w, j.from) || isWall(w, j.to) || !isFiniteValue(j.reward)) return WorldError::BadJump;
        // An episode ends in a terminal: nothing leaves it, so a jump from one would mean different things to a
        // planner (actions and a value) and to a learner (the episode is over).
        if (isTerminal(w, j.from)) return WorldError::BadJump;
    }
    if (w.wind)
        for (int32_t c = 0; c < w.cols; ++c)
            if (w.wind[c] < 0) return WorldError::BadWind;
    return WorldError::None;
}

const Jump* jumpFrom(const GridWorld& w, StateId s) {
    for (int32_t i = 0; i < w.jumpCount; ++i)
        if (w.jumps[i].from == s) return &w.jumps[i];
    return nullptr;
}

namespace {
// The cell next to `s` (at row r, column c) in direction `action`, or
// kNoState off the grid or into a wall. Taking r and c from the caller saves
// the division that rowOf()/colOf() cost on every step.
inline StateId adjacent(const GridWorld& w, StateId s, int32_t r, int32_t c, int action) {
    StateId n;
    switch (action) {
    case Up: n = r > 0 ? s - w.cols : kNoState; break;
    case Down: n = r + 1 < w.rows ? s + w.cols : kNoState; break;
    case Left: n = c > 0 ? s - 1 : kNoState; break;
    default: n = c + 1 < w.cols ? s + 1 : kNoState; break;
    }
    return n == kNoState || isWall(w, n) ? kNoState : n;
}

inline void split(const GridWorld& w, StateId s, int32_t* r, int32_t* c) {
    *r = s / w.cols;
    *c = s - *r * w.cols;
}
}  // namespace

StateId neighbour(const GridWorld& w, StateId s, int action) {
    int32_t r, c;
    split(w, s, &r, &c);
    return adjacent(w, s, r, c, action);
}

ActionMask availableActions(const GridWorld& w, StateId s) {
    if (jumpFrom(w, s)) return 0xF;
    const CellKind kind = cellKind(w, s);
    if (kind == CellKind::Wall || kind == CellKind::Terminal) return 0;
    if (w.edges == EdgeRule::Bounce) return 0xF;
    int32_t r, c;
    split(w, s, &r, &c);
    ActionMask mask = 0;
    for (int a = 0; a < kActionCount; ++a)
        if (adjacent(w, s, r, c, a) != kNoState) mask |= actionBit(a);
    return mask;
}

namespace {
// Rules 3 to 5 for a move that goes in `direction`: blocked moves stay,
// then wind pushes up, then a cliff sends the agent to the start.
StateId landing(const GridWorld& w, StateId s, int32_t r, int32_t c, int direction) {
    StateId at = adjacent(w, s, r, c, direction);
    if (at == kNoState) at = s;
    if (w.wind) {
        const int push = w.wind[c];
        for (int i = 0; i < push; ++i) {
            const StateId up = neighbour(w, at, Up);
            if (up == kNoState) break;
            at = up;
        }
    }
    return at;
}

Outcome resolve(const GridWorld& w, StateId s, int action, StateId at, Value probability) {
    Outcome o;
    o.reward = tableReward(w, s, action) + arrivalReward(w, at);
    o.next = cellKind(w, at) == CellKind::Cliff ? w.start : at;
    o.probability = probability;
    return o;
}
}  // namespace

int transitionOutcomes(const GridWorld& w, StateId s, int action, Outcome out[kMaxOutcomes]) {
    if (!hasAction(availableActions(w, s), action)) return 0;
    if (const Jump* j = jumpFrom(w, s)) {
        out[0].next = j->to;
        out[0].probability = 1;
        out[0].reward = j->reward;
        return 1;
    }
    int32_t r, c;
    split(w, s, &r, &c);
    int count = 0;
    const Value straight = 1 - w.slip;
    if (straight > 0) out[count++] = resolve(w, s, action, landing(w, s, r, c, action), straight);
    if (w.slip > 0) {
        int side[2];
        perpendicularActions(action, side);
        for (int k = 0; k < 2; ++k) {
            const Outcome o = resolve(w, s, action, landing(w, s, r, c, side[k]), w.slip / 2);
            int same = -1;
            for (int i = 0; i < count; ++i)
                if (out[i].next == o.next && out[i].reward == o.reward) same = i;
            if (same >= 0)
                out[same].probability += o.probability;
            else
                out[count++] = o;
        }
    }
    return count;
}

Outcome intendedOutcome(const GridWorld& w, StateId s, int action) {
    if (const Jump* j = jumpFrom(w, s)) {
        Outcome o = {j->to, 1, j->reward};
        return o;
    }
    Outcome none = {kNoState, 0, 0};
    const CellKind kind = cellKind(w, s);
    if (kind == CellKind::Wall || kind == CellKind::Terminal || action < 0 || action >= kActionCount) return none;
    // Only the action taken is checked: this is the environment step of every learner.
    int32_t r, c;
    split(w, s, &r, &c);
    if (w.edges == EdgeRule::Block && adjacent(w, s, r, c, action) == kNoState) return none;
    return resolve(w, s, action, landing(w, s, r, c, action), 1);
}

bool isPlainDeterministic(const GridWorld& w) {
    if (w.slip != 0 || w.jumpCount != 0) return false;
    if (w.wind)
        for (int32_t c = 0; c < w.cols; ++c)
            if (w.wind[c] != 0) return false;
    if (w.cells)
        for (StateId s = 0; s < stateCount(w); ++s)
            if (w.cells[s] == CellKind::Cliff) return false;
    return true;
}

}  // namespace core
}  // namespace crawlerlab
