// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_document.h"

#include <algorithm>

#include "app/gui/world/world_edit_command.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui {

namespace {
const char* actionName(int action) {
    static const char* const names[] = {
        QT_TRANSLATE_NOOP("WorldDocument", "up"), QT_TRANSLATE_NOOP("WorldDocument", "down"),
        QT_TRANSLATE_NOOP("WorldDocument", "left"), QT_TRANSLATE_NOOP("WorldDocument", "right")};
    return action >= 0 && action < core::kActionCount ? names[action] : "?";
}
}  // namespace

QString cellKindLabel(core::CellKind kind) {
    switch (kind) {
    case core::CellKind::Free: return WorldDocument::tr("free");
    case core::CellKind::Wall: return WorldDocument::tr("wall");
    case core::CellKind::Start: return WorldDocument::tr("start");
    case core::CellKind::Terminal: return WorldDocument::tr("terminal");
    case core::CellKind::Cliff: return WorldDocument::tr("cliff");
    }
    return QString();
}

bool differsInStructure(const World& a, const World& b) {
    World withRewards = b;
    withRewards.rewards = a.rewards;
    withRewards.arrive = a.arrive;
    withRewards.name = a.name;
    withRewards.description = a.description;
    return a.rows != b.rows || a.cols != b.cols || a.rewards.size() != b.rewards.size() || a != withRewards;
}

World resizedWorld(const World& world, int rows, int cols) {
    World out = World::blank(rows, cols);
    out.name = world.name;
    out.description = world.description;
    out.slip = world.slip;
    out.edges = world.edges;
    if (!world.arrive.empty()) out.arrive.assign(static_cast<size_t>(rows * cols), 0);
    const auto moved = [&](core::StateId s) {
        const int row = s / world.cols, col = s % world.cols;
        return row < rows && col < cols ? row * cols + col : core::kNoState;
    };
    for (int row = 0; row < std::min(rows, world.rows); ++row) {
        for (int col = 0; col < std::min(cols, world.cols); ++col) {
            const core::StateId from = world.stateAt(row, col), to = out.stateAt(row, col);
            out.cells[to] = world.cells[from];
            for (int a = 0; a < core::kActionCount; ++a) out.reward(row, col, a) = world.reward(row, col, a);
            if (!world.arrive.empty()) out.arrive[to] = world.arrive[from];
        }
    }
    for (const core::Jump& jump : world.jumps) {
        core::Jump kept = jump;
        kept.from = moved(jump.from);
        kept.to = moved(jump.to);
        if (kept.from != core::kNoState && kept.to != core::kNoState) out.jumps.push_back(kept);
    }
    if (!world.wind.empty()) {
        out.wind.assign(static_cast<size_t>(cols), 0);
        std::copy_n(world.wind.begin(), std::min(cols, world.cols), out.wind.begin());
    }
    // A start cut off goes to (0, 0), which is then made the start cell.
    out.start = moved(world.start);
    if (out.start == core::kNoState) {
        out.start = 0;
        out.cells[0] = core::CellKind::Start;
    }
    return out;
}

WorldDocument::WorldDocument(QObject* parent) : QObject(parent) {
    connect(&stack_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

WorldDocument::~WorldDocument() {
    // ~QUndoStack clears the stack, which emits cleanChanged for a modified world. Relayed, it would reach
    // listeners in the middle of their own destruction: the main window owns this document, so its slot
    // would run on a MainWindow already destroyed down to its QWidget base (found by UBSan).
    disconnect(&stack_, nullptr, this, nullptr);
}

void WorldDocument::load(const World& world, const QString& path) {
    const bool wasModified = isModified();
    stack_.clear();
    world_ = world;
    path_ = path;
    emit loaded(world_);
    if (wasModified) emit modifiedChanged(false);
}

void WorldDocument::edit(const World& after, const QString& text) {
    if (after == world_) return;
    stack_.push(new WorldEditCommand(*this, world_, after, text));
}

void WorldDocument::apply(const World& world) {
    const bool structural = differsInStructure(world_, world);
    world_ = world;
    emit edited(world_, structural);
}

void WorldDocument::setReward(int row, int col, int action, double value) {
    if (row < 0 || row >= world_.rows || col < 0 || col >= world_.cols) return;
    World after = world_;
    after.reward(row, col, action) = static_cast<core::Value>(value);
    edit(after, tr("Reward %1 of (%2, %3) = %4").arg(tr(actionName(action))).arg(row).arg(col).arg(value));
}

void WorldDocument::setCellKind(int row, int col, core::CellKind kind) {
    if (row < 0 || row >= world_.rows || col < 0 || col >= world_.cols) return;
    World after = world_;
    const core::StateId s = after.stateAt(row, col);
    if (kind == core::CellKind::Start) {
        // One start: the old start cell becomes free.
        if (after.cells[after.start] == core::CellKind::Start) after.cells[after.start] = core::CellKind::Free;
        after.start = s;
    } else if (s == after.start) {
        return;  // the start must stay somewhere: paint the start elsewhere first
    }
    after.cells[s] = kind;
    edit(after, tr("Cell (%1, %2) made %3").arg(row).arg(col).arg(cellKindLabel(kind)));
}

void WorldDocument::setArrivalReward(int row, int col, double value) {
    if (row < 0 || row >= world_.rows || col < 0 || col >= world_.cols) return;
    World after = world_;
    if (after.arrive.empty()) after.arrive.assign(static_cast<size_t>(after.stateCount()), 0);
    after.arrive[after.stateAt(row, col)] = static_cast<core::Value>(value);
    edit(after, tr("Arrival reward of (%1, %2) = %3").arg(row).arg(col).arg(value));
}

void WorldDocument::resize(int rows, int cols) {
    if (rows < 1 || cols < 1 || (rows == world_.rows && cols == world_.cols)) return;
    edit(resizedWorld(world_, rows, cols), tr("Size %1 x %2").arg(rows).arg(cols));
}

void WorldDocument::setSlip(double slip) {
    World after = world_;
    after.slip = static_cast<core::Value>(slip);
    edit(after, tr("Slip = %1").arg(slip));
}

void WorldDocument::setName(const QString& name) {
    World after = world_;
    after.name = name;
    edit(after, tr("Name = %1").arg(name));
}

void WorldDocument::setDescription(const QString& description) {
    World after = world_;
    after.description = description;
    edit(after, tr("Description changed"));
}

void WorldDocument::setEdges(core::EdgeRule edges) {
    World after = world_;
    after.edges = edges;
    edit(after, edges == core::EdgeRule::Block ? tr("Edges block") : tr("Edges bounce"));
}

bool WorldDocument::loadPreset(const QString& name, QString* error) {
    const std::optional<World> preset = loadWorld(QStringLiteral("preset:") + name, error);
    if (!preset) return false;
    edit(*preset, tr("Preset %1").arg(name));
    return true;
}

bool WorldDocument::save(const QString& path, QString* error) {
    if (!saveWorld(world_, path, error)) return false;
    path_ = path;
    stack_.setClean();
    return true;
}

}  // namespace crawlerlab::gui
