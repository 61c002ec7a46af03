// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/crawler_geometry.h"

#include <math.h>

namespace crawlerlab {
namespace core {

namespace {
Value bucketAngle(Value lo, Value hi, int32_t count, int32_t index) {
    if (count <= 1) return lo;
    return lo + (hi - lo) * static_cast<Value>(index) / static_cast<Value>(count - 1);
}

// Where the straight segment p0 -> p1 crosses z = -d, measured along x.
Value crossingX(Point p0, Point p1, Value d) {
    const Value t = (-d - p0.z) / (p1.z - p0.z);
    return p0.x + t * (p1.x - p0.x);
}
}  // namespace

JointAngles cellAngles(const CrawlerGeometry& g, StateId s) {
    const int32_t cols = g.cols > 0 ? g.cols : 1;
    JointAngles q;
    q.arm = bucketAngle(g.armMin, g.armMax, g.rows, s / cols);
    q.hand = bucketAngle(g.handMin, g.handMax, g.cols, s % cols);
    return q;
}

JointAngles lerpAngles(JointAngles a, JointAngles b, Value t) {
    JointAngles q;
    q.arm = a.arm + (b.arm - a.arm) * t;
    q.hand = a.hand + (b.hand - a.hand) * t;
    return q;
}

Value handBodyAngle(const CrawlerGeometry& g, JointAngles q) { return g.handRelativeToArm ? q.arm + q.hand : q.hand; }

Point elbowInBody(const CrawlerGeometry& g, JointAngles q) {
    Point p;
    p.x = g.mount.x + g.armLength * cosf(q.arm);
    p.z = g.mount.z + g.armLength * sinf(q.arm);
    return p;
}

Point tipInBody(const CrawlerGeometry& g, JointAngles q) {
    Point p = elbowInBody(g, q);
    const Value h = handBodyAngle(g, q);
    p.x += g.handLength * cosf(h);
    p.z += g.handLength * sinf(h);
    return p;
}

Point rotatePoint(Point p, Value angle) {
    const Value c = cosf(angle), s = sinf(angle);
    Point r;
    r.x = p.x * c - p.z * s;
    r.z = p.x * s + p.z * c;
    return r;
}

Value contactPitch(Point tip, Value groundDepth) {
    if (!tipGrounded(tip, groundDepth)) return 0;
    // R sin(phi + alpha) = -d with alpha the tip's polar angle; the root with
    // phi + alpha in (-pi/2, 0] is the one reached by tilting up from phi = 0.
    const Value r = sqrtf(tip.x * tip.x + tip.z * tip.z);
    if (r <= groundDepth) return 0;
    const Value phi = asinf(-groundDepth / r) - atan2f(tip.z, tip.x);
    return phi > 0 ? phi : 0;
}

Value groundReach(Point tip, Value groundDepth) {
    const Value r2 = tip.x * tip.x + tip.z * tip.z - groundDepth * groundDepth;
    return r2 > 0 ? sqrtf(r2) : 0;
}

Value tipStroke(Point p0, Point p1, Value groundDepth) {
    const bool down0 = tipGrounded(p0, groundDepth);
    const bool down1 = tipGrounded(p1, groundDepth);
    if (down0 && down1) return groundReach(p0, groundDepth) - groundReach(p1, groundDepth);
    // Touch-down: the tip meets the ground (untilted, so the reach is the
    // crossing's x) and holds that point to the end of the move.
    if (down1) return crossingX(p0, p1, groundDepth) - groundReach(p1, groundDepth);
    // Lift-off: the tip holds its point until it leaves the ground at the crossing.
    if (down0) return groundReach(p0, groundDepth) - crossingX(p0, p1, groundDepth);
    return 0;
}

}  // namespace core
}  // namespace crawlerlab
