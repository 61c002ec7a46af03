// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The kinematic crawler as a grid environment: cells are joint positions,
// the four actions move one joint one bucket (blocked at the joint limits),
// a move is interpolated in sub-steps and the reward is the body's
// displacement as the wheel encoder counts it. Config and state are owned by
// the caller; docs/crawler-model.md has the equations.
#include "core/crawler_surface.h"
#include "core/grid_world.h"
#include "core/rng.h"

namespace crawlerlab {
namespace core {

enum class EncoderNoise : uint8_t {
    None,
    Uniform,  ///< uniform in [-amplitude, amplitude] counts
    Gaussian  ///< approximately normal, standard deviation `amplitude` counts (sum of four uniforms)
};

struct CrawlerEncoder {
    Value countsPerUnit;  ///< encoder counts per unit of body travel
    bool wholeCounts;     ///< true: the counter changes by whole ticks, floor(x * countsPerUnit)
    EncoderNoise noise;
    Value noiseAmplitude;
    uint32_t seed;  ///< seeds CrawlerState::rng in resetCrawler()
};

struct CrawlerConfig {
    CrawlerGeometry geometry;
    Surface surface;
    CrawlerEncoder encoder;
    int32_t subSteps;  ///< straight sub-moves per grid move; 1 is CS188's single-chord rule
    StateId start;
};

/** An exact encoder: fractional counts, one count per unit, no noise. */
CrawlerEncoder exactEncoder();

/**
 * The UC Berkeley CS188 crawler (crawler.py of the "reinforcement" project):
 * arm 60, hand 40 (its angle taken from the body), body 80 x 40 with the arm
 * at its top front corner, arm -pi/6..pi/6 in 9 buckets (rows), hand
 * -5pi/6..0 in 13 buckets (columns), start bucket (4, 6), carpet, one
 * sub-step: its reward, the change of the body's x, is crawler.py's
 * displacement().
 */
CrawlerConfig cs188Crawler();

/**
 * Straight sub-moves per grid move that stand for the virtual robot's servos (firmware/sim), which slew
 * continuously: 64 pieces put touch-down and lift-off within 1/64 of a move of where the slewing tip crosses.
 */
const int32_t kRobotSubSteps = 64;

/**
 * The virtual robot's crawler: the CS188 geometry at the firmware's grid (row r and column c are the servo
 * pulses 1.0 + r / (rows - 1) ms and 1.0 + c / (cols - 1) ms over the CS188 joint ranges, docs/hardware.md),
 * start in the middle cell (rows / 2, cols / 2) as the firmware's, `surface`, an exact encoder and
 * kRobotSubSteps. tabulateCrawlerRewards() of it is the surface the robot walks on, as a table.
 */
CrawlerConfig robotCrawler(int32_t rows, int32_t cols, const Surface& surface);

/** The caller-owned state of one simulated crawler. */
struct CrawlerState {
    StateId cell;
    Value bodyX;     ///< the rear wheels' x
    int32_t counts;  ///< the encoder's counter: floor(bodyX * countsPerUnit) for whole counts
    Rng rng;         ///< encoder noise
};

/** Puts the crawler at the start cell, x = 0, and seeds its noise. */
void resetCrawler(const CrawlerConfig& config, CrawlerState& state);

inline StateId stateCount(const CrawlerConfig& config) {
    return config.geometry.rows * config.geometry.cols;
}

/** The cell one action away, or kNoState at a joint limit (EdgeRule::Block). */
StateId crawlerNeighbour(const CrawlerConfig& config, StateId s, int action);

/** The available actions of `s`: the moves that stay within the joint limits. */
ActionMask availableActions(const CrawlerConfig& config, StateId s);

/** Available (state, action) pairs over the whole grid. */
int32_t stateActionPairs(const CrawlerConfig& config);

/**
 * The body's displacement over the first fraction t (0..1) of the move from
 * `s` by `action`, summed over the sub-steps; 0 when the action is not available.
 */
Value moveDisplacement(const CrawlerConfig& config, StateId s, int action, Value t = 1);

struct CrawlerStep {
    StateId next;        ///< kNoState when the action is not available (the state is unchanged)
    Value displacement;  ///< body x-displacement in length units
    Value reward;        ///< what the encoder counted, noise included
};

/** Takes `action` from state.cell, moving the body and counting the encoder. */
CrawlerStep crawlerStep(const CrawlerConfig& config, CrawlerState& state, int action);

/**
 * Everything a painter needs, in world coordinates (x forward from the
 * origin of the run, z up from the snow line / floor at the wheels).
 */
struct CrawlerPose {
    JointAngles joints;
    Value bodyX;
    Value pitch;  ///< nose up, about the rear wheels
    Point rearWheel;
    Point frontBottom, frontTop, rearTop;  ///< the body's outline with rearWheel
    Point mount;
    Point elbow;
    Point tip;
    bool contact;  ///< the tip is on the ground (it tilts the body and pushes)
};

/** The pose at joint angles `q` with the rear wheels at x = bodyX: the body tilts onto a grounded tip. */
CrawlerPose crawlerPoseAt(const CrawlerConfig& config, JointAngles q, Value bodyX);

/** The pose of cell `s` with the rear wheels at x = bodyX. */
CrawlerPose crawlerPose(const CrawlerConfig& config, StateId s, Value bodyX);

/**
 * The pose a fraction t (0..1) through the move from `s` by `action`, which
 * started with the wheels at `bodyX`: joints interpolated, the body moved by
 * moveDisplacement(config, s, action, t). For animating a step.
 */
CrawlerPose crawlerMovePose(const CrawlerConfig& config, StateId s, int action, Value bodyX, Value t);

/**
 * The expected reward of every (state, action), laid out like
 * GridWorld::rewards, [s * 4 + a], 0 where the action is not available.
 * Noise has mean 0, and whole counts average to the fractional count over
 * the encoder's phase, so the expectation is displacement * countsPerUnit.
 */
void tabulateCrawlerRewards(const CrawlerConfig& config, Value* rewards);

/**
 * A grid world over `rewards` (from tabulateCrawlerRewards) with blocked
 * edges and the crawler's start: core's planner and policy cycle solve it.
 */
GridWorld crawlerGridWorld(const CrawlerConfig& config, const Value* rewards);

}  // namespace core
}  // namespace crawlerlab
