// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What a robot view needs to animate an environment in the paper's x-z
// projection. An environment that simulates a body (the kinematic crawler)
// offers it through Environment::animation(); views and the CLI's render
// command draw its scenes with CrawlerPainter (sdk/painting/crawler_painter.h).
#include "core/crawler_kinematics.h"

namespace crawlerlab {

/** One picture of the robot: its pose and the ground it stands on. */
struct CrawlerScene {
    core::CrawlerPose pose{};
    core::SurfaceKind surface = core::SurfaceKind::Carpet;
    /** Snow only: the hard ground is this far below the snow line z = 0 (where the wheels ride). */
    core::Value snowDepth = 0;
    /** A length that spans the robot (body plus arm plus hand): views scale so it fits. */
    core::Value extent = 1;
    core::Value bodyHeight = 1;
    /** The distance counter: the body's travel and what the encoder counted for it. */
    double distance = 0;
    double counts = 0;
    /** The depth of the ground the tip pushes on: 0, or snowDepth in snow. */
    core::Value groundZ() const { return surface == core::SurfaceKind::Snow ? -snowDepth : 0; }
};

/**
 * Poses of an environment's robot, as pure functions of the step shown, so a
 * view may ask from its own thread while a runner steps the environment.
 * The view keeps the body's position itself: it starts at 0 after reset()
 * and grows by displacement() with every step it replays.
 */
class EnvironmentAnimation {
public:
    virtual ~EnvironmentAnimation() = default;

    /**
     * The scene a fraction t (0..1) through the move from `state` by `action`,
     * the body's rear wheels at `bodyX` when the move began; `action` -1 shows
     * the robot standing in `state`.
     */
    virtual CrawlerScene scene(core::StateId state, int action, double bodyX, double t) const = 0;

    /** How far the body travels in the move from `state` by `action` (0 when it is not available). */
    virtual double displacement(core::StateId state, int action) const = 0;
};

}  // namespace crawlerlab
