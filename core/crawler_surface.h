// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Surfaces that change the crawler's physics, not just a reward scale: the
// paper's robot learned different gaits on a carpet, a slippery table and
// (as a reward pattern) deep snow (paper, Figures 7, 9 and 10).
#include "core/crawler_geometry.h"

namespace crawlerlab {
namespace core {

enum class SurfaceKind : uint8_t {
    Carpet,  ///< grips: a grounded tip holds its ground point
    Table,   ///< slippery: outside its friction cone the tip slides back `slip` of its stroke
    Snow     ///< the tip sinks to `snowDepth`; moving through the snow drags the body back
};

/** "carpet", "table", "snow"; "unknown" otherwise. */
const char* surfaceName(SurfaceKind kind);

/** Parses a surface name; returns false when it is not one. */
bool surfaceFromName(const char* name, SurfaceKind* kind);

struct Surface {
    SurfaceKind kind;
    /**
     * Table: the fraction f of its stroke a slipping tip slides back, so the
     * body gains (1 - f) of it.
     */
    Value slip;
    /**
     * Table: the half-angle of the friction cone, atan(mu), from the
     * downward vertical. A tip pushing along the hand link inside the cone
     * grips; outside it slips. Use >= pi/2 for a tip that always slips.
     */
    Value frictionAngle;
    /** Snow: how far below the snow line the hard ground is (the tip sinks this deep). */
    Value snowDepth;
    /**
     * Snow: the resistance, as the fraction of the tip's horizontal travel
     * through the snow (between the snow line and the ground) that drags the
     * body backwards, whichever way the tip moves.
     */
    Value snowDrag;
};

/** A carpet: full grip, ground at the wheels' level. */
Surface carpetSurface();

/** A slippery table; the defaults (slip 0.75, friction angle 0.35 rad, mu ~ 0.36) are used in the tests and docs. */
Surface tableSurface(Value slip = 0.75f, Value frictionAngle = 0.35f);

/** Deep snow; the defaults (depth 12, drag 0.5) are in units of the CS188 geometry. */
Surface snowSurface(Value depth = 12, Value drag = 0.5f);

/** The surface of `kind` with its defaults above. */
Surface defaultSurface(SurfaceKind kind);

/** How far below the wheels' level the tip finds ground it can push on. */
inline Value groundDepth(const Surface& surface) { return surface.kind == SurfaceKind::Snow ? surface.snowDepth : 0; }

/**
 * The body's x-displacement in one straight sub-move of the joints from `q0`
 * to `q1` on `surface` (the tip's stroke, less what slips or drags).
 */
Value subMoveDisplacement(const CrawlerGeometry& g, const Surface& surface, JointAngles q0, JointAngles q1);

}  // namespace core
}  // namespace crawlerlab
