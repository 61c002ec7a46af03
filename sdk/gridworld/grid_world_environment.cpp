// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/gridworld/grid_world_environment.h"

#include "core/sampling.h"

namespace crawlerlab {

namespace {
// The world's randomness is a stream apart from the agent's, derived from the same seed the way
// crawlerlab-cli learn derives it, so a run through the plugins repeats a run of the CLI exactly.
const uint32_t kWorldStreamSalt = 0x5bd1e995u;
}  // namespace

GridWorldEnvironment::GridWorldEnvironment(World world) : world_(std::move(world)), view_(world_.view()) {
    seed(1);
}

core::ActionMask GridWorldEnvironment::availableActions(core::StateId state) const {
    if (state < 0 || state >= world_.stateCount()) return 0;
    return core::availableActions(view_, state);
}

StepResult GridWorldEnvironment::step(core::StateId state, int action) {
    StepResult result;
    if (state < 0 || state >= world_.stateCount() || action < 0 || action >= core::kActionCount) return result;
    const core::Outcome outcome = core::sampleTransition(view_, state, action, rng_);
    result.next = outcome.next;
    if (outcome.next == core::kNoState) return result;
    result.reward = outcome.reward;
    result.terminal = core::isTerminal(view_, outcome.next);
    return result;
}

bool GridWorldEnvironment::replaceModel(const World& world, QString* error) {
    const size_t states = static_cast<size_t>(world.rows) * static_cast<size_t>(world.cols);
    // A world whose tables do not match its size would make step() read past them: refused, nothing changes.
    if (world.rows <= 0 || world.cols <= 0 || world.cells.size() != states ||
        world.rewards.size() != states * core::kActionCount || (!world.arrive.empty() && world.arrive.size() != states) ||
        world.start < 0 || world.start >= world.stateCount()) {
        if (error) *error = QStringLiteral("the new world's tables do not match its size");
        return false;
    }
    // What a world file could not hold either (a jump off the grid or from a terminal, a slip beyond 1, ...).
    if (core::validateWorld(world.view()) != core::WorldError::None) {
        if (error) *error = QStringLiteral("the new world is not valid (docs/world-format.md)");
        return false;
    }
    world_ = world;
    view_ = world_.view();
    return true;
}

void GridWorldEnvironment::seed(uint32_t seed) {
    rng_.reseed(seed ^ kWorldStreamSalt);
}

}  // namespace crawlerlab
