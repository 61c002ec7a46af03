// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/crawler_surface.h"

#include <math.h>

namespace crawlerlab {
namespace core {

namespace {
const Value kHalfPi = 1.57079632679f;

bool sameName(const char* a, const char* b) {
    while (*a && *a == *b) ++a, ++b;
    return *a == *b;
}

// Table: the hand link pushes along itself; Coulomb friction holds while the
// push is within atan(mu) of the normal (the downward vertical).
bool insideFrictionCone(const CrawlerGeometry& g, const Surface& surface, JointAngles q) {
    const Point tip = tipInBody(g, q);
    const Value world = handBodyAngle(g, q) + contactPitch(tip, 0);
    return absValue(world + kHalfPi) <= surface.frictionAngle;
}
}  // namespace

const char* surfaceName(SurfaceKind kind) {
    switch (kind) {
    case SurfaceKind::Carpet: return "carpet";
    case SurfaceKind::Table: return "table";
    case SurfaceKind::Snow: return "snow";
    }
    return "unknown";
}

bool surfaceFromName(const char* name, SurfaceKind* kind) {
    const SurfaceKind all[3] = {SurfaceKind::Carpet, SurfaceKind::Table, SurfaceKind::Snow};
    for (int i = 0; i < 3; ++i) {
        if (sameName(name, surfaceName(all[i]))) {
            *kind = all[i];
            return true;
        }
    }
    return false;
}

Surface defaultSurface(SurfaceKind kind) {
    switch (kind) {
    case SurfaceKind::Table: return tableSurface();
    case SurfaceKind::Snow: return snowSurface();
    default: return carpetSurface();
    }
}

Surface carpetSurface() {
    Surface s = {SurfaceKind::Carpet, 0, kHalfPi, 0, 0};
    return s;
}

Surface tableSurface(Value slip, Value frictionAngle) {
    Surface s = {SurfaceKind::Table, slip, frictionAngle, 0, 0};
    return s;
}

Surface snowSurface(Value depth, Value drag) {
    Surface s = {SurfaceKind::Snow, 0, kHalfPi, depth, drag};
    return s;
}

Value subMoveDisplacement(const CrawlerGeometry& g, const Surface& surface, JointAngles q0, JointAngles q1) {
    const Value depth = groundDepth(surface);
    const Point p0 = tipInBody(g, q0);
    const Point p1 = tipInBody(g, q1);
    const Value stroke = tipStroke(p0, p1, depth);
    switch (surface.kind) {
    case SurfaceKind::Carpet: return stroke;
    case SurfaceKind::Table:
        if (stroke == 0 || insideFrictionCone(g, surface, lerpAngles(q0, q1, 0.5f))) return stroke;
        return stroke * (1 - surface.slip);
    case SurfaceKind::Snow: {
        // The tip is in the snow (below the snow line, above the ground) at
        // the middle of the sub-move: it ploughs, and the snow holds the body back.
        const Value midZ = 0.5f * (p0.z + p1.z);
        if (midZ < 0 && midZ >= -depth) return stroke - surface.snowDrag * absValue(p1.x - p0.x);
        return stroke;
    }
    }
    return stroke;
}

}  // namespace core
}  // namespace crawlerlab
