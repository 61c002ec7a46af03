// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/world.h"

namespace crawlerlab {

World World::blank(int rows, int cols) {
    World w;
    w.rows = rows;
    w.cols = cols;
    const size_t n = rows > 0 && cols > 0 ? static_cast<size_t>(rows) * static_cast<size_t>(cols) : 0;
    w.cells.assign(n, core::CellKind::Free);
    w.rewards.assign(n * core::kActionCount, 0);
    return w;
}

core::GridWorld World::view() const {
    core::GridWorld g;
    g.rows = rows;
    g.cols = cols;
    // Empty optional arrays become null, which core/ reads as "all free", "all zero" or "no wind".
    g.cells = cells.empty() ? nullptr : cells.data();
    g.rewards = rewards.empty() ? nullptr : rewards.data();
    g.arrive = arrive.empty() ? nullptr : arrive.data();
    g.jumps = jumps.empty() ? nullptr : jumps.data();
    g.jumpCount = static_cast<int32_t>(jumps.size());
    g.wind = wind.empty() ? nullptr : wind.data();
    g.slip = slip;
    g.edges = edges;
    g.start = start;
    return g;
}

bool World::endsEpisodes() const {
    const core::GridWorld g = view();
    for (core::StateId s = 0; s < stateCount(); ++s)
        if (!core::isWall(g, s) && core::availableActions(g, s) == 0) return true;  // terminals have none either
    return false;
}

namespace {

// The start is the `start` field; a Start cell moves like a free one, so
// the two kinds compare equal (a world file cannot tell them apart either).
core::CellKind comparable(core::CellKind kind) {
    return kind == core::CellKind::Start ? core::CellKind::Free : kind;
}

core::CellKind cellAt(const std::vector<core::CellKind>& cells, size_t i) {
    return i < cells.size() ? comparable(cells[i]) : core::CellKind::Free;
}

// Optional arrays: empty means all zero, so an empty and an all-zero array are the same world.
template <typename T>
bool sameOptional(const std::vector<T>& a, const std::vector<T>& b, size_t n) {
    for (size_t i = 0; i < n; ++i) {
        const T x = i < a.size() ? a[i] : T(0);
        const T y = i < b.size() ? b[i] : T(0);
        if (!(x == y)) return false;
    }
    return a.size() <= n && b.size() <= n;
}

bool sameJump(const core::Jump& a, const core::Jump& b) {
    return a.from == b.from && a.to == b.to && a.reward == b.reward;
}

}  // namespace

bool World::operator==(const World& other) const {
    if (name != other.name || description != other.description) return false;
    if (rows != other.rows || cols != other.cols || slip != other.slip || edges != other.edges || start != other.start)
        return false;
    const size_t n = static_cast<size_t>(stateCount());
    if (cells.size() > n || other.cells.size() > n) return false;
    for (size_t i = 0; i < n; ++i)
        if (cellAt(cells, i) != cellAt(other.cells, i)) return false;
    if (!sameOptional(rewards, other.rewards, n * core::kActionCount)) return false;
    if (!sameOptional(arrive, other.arrive, n)) return false;
    if (!sameOptional(wind, other.wind, static_cast<size_t>(cols))) return false;
    if (jumps.size() != other.jumps.size()) return false;
    for (size_t i = 0; i < jumps.size(); ++i)
        if (!sameJump(jumps[i], other.jumps[i])) return false;
    return true;
}

}  // namespace crawlerlab
