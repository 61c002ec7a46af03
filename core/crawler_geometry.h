// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The crawler's rigid geometry: a body on its rear wheels, a two-link arm
// (upper joint q_y "arm", lower joint q_x "hand") and the grid of joint
// positions. Pure functions of caller-owned structs; the model, its equations
// and the figures are in docs/crawler-model.md.
#include "core/types.h"

namespace crawlerlab {
namespace core {

/** A point in the x-z plane (the paper's x-z projection): x forward, z up. */
struct Point {
    Value x;
    Value z;
};

/** The two joint angles in radians, measured counter-clockwise (positive lifts the arm). */
struct JointAngles {
    Value arm;   ///< q_y, the upper joint, from the body's forward axis
    Value hand;  ///< q_x, the lower joint: from the body's axis, or from the arm (handRelativeToArm)
};

/**
 * Lengths in one unit of choice (CS188 uses pixels). The body frame has its
 * origin where the rear wheels touch the ground, x along the body's bottom.
 * Row r of the grid is the arm angle armMin + r (armMax - armMin) / (rows - 1),
 * column c the hand angle likewise: rows are the paper's vertical joint g_y,
 * columns its horizontal joint g_x. A reversed range (min > max) flips the grid.
 */
struct CrawlerGeometry {
    Value armLength;
    Value handLength;
    Value bodyLength;  ///< drawing and the pose query; the physics only needs the mount
    Value bodyHeight;
    Point mount;       ///< the arm joint in the body frame
    Value armMin, armMax;
    Value handMin, handMax;
    bool handRelativeToArm;  ///< false: CS188's convention, the hand angle is taken from the body
    int32_t rows;
    int32_t cols;
};

/** The joint angles of grid cell `s` (row * cols + col). */
JointAngles cellAngles(const CrawlerGeometry& g, StateId s);

/** Linear interpolation of the joint angles, fraction t of the way from `a` to `b`. */
JointAngles lerpAngles(JointAngles a, JointAngles b, Value t);

/** The hand link's direction relative to the body's forward axis. */
Value handBodyAngle(const CrawlerGeometry& g, JointAngles q);

/** The elbow (end of the arm link) in the body frame, before the body tilts. */
Point elbowInBody(const CrawlerGeometry& g, JointAngles q);

/** The arm tip (end of the hand link) in the body frame, before the body tilts. */
Point tipInBody(const CrawlerGeometry& g, JointAngles q);

/** `p` turned counter-clockwise by `angle` about the body frame's origin (the rear wheels). */
Point rotatePoint(Point p, Value angle);

/** True when the untilted tip is below the ground line z = -groundDepth: it touches and tilts the body. */
inline bool tipGrounded(Point tip, Value groundDepth) { return tip.z < -groundDepth; }

/**
 * The pitch (nose up, >= 0) about the rear wheels that lifts a grounded tip
 * onto the ground line z = -groundDepth: solve px sin(phi) + pz cos(phi) = -d.
 * With d = 0 it is CS188's getRotationAngle(), atan(-pz / px). 0 when not grounded.
 */
Value contactPitch(Point tip, Value groundDepth);

/**
 * How far ahead of the rear wheels a grounded tip stands once the body has
 * tilted: sqrt(|p|^2 - d^2) (the tilt keeps |p| and puts the tip at depth d).
 */
Value groundReach(Point tip, Value groundDepth);

/**
 * The tip's stroke in one straight (sub-)move of the untilted tip from p0 to
 * p1: how far its ground point moves backwards relative to the rear wheels,
 * so how far a gripping tip pushes the body forward. 0 when the tip stays
 * above the ground line; when it touches down or lifts off in the move, the
 * crossing is interpolated linearly (CS188's displacement()).
 */
Value tipStroke(Point p0, Point p1, Value groundDepth);

}  // namespace core
}  // namespace crawlerlab
