// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What the laboratory crawler's two joints have to hold, from its kinematics:
// the weight of the links (the hand servo rides at the elbow) and, while the
// tip stands on the ground, the ground's force on the tip. The body pivots on
// its rear wheels, so the tip carries N = W x_com / x_tip of the weight W
// (moments about the wheels); while the tip pushes the body forward it also
// carries the wheels' rolling resistance F = c_rr (W - N). A joint at J holds
// the moment of these forces about J, r_x N - r_z F, against the links' weight.
// The CS188 geometry's unit is taken as kMetersPerUnit; the lab robot's masses
// are estimates (two AX-12 of 55 g, an aluminium frame, the board, an 11.1 V
// battery), documented in docs/hardware.md, "The virtual lab crawler".
#include "core/crawler_geometry.h"
#include "core/crawler_surface.h"

namespace crawlerlab {
namespace firmware {

struct LabCrawlerMasses {
    double metersPerUnit = 0.002;  ///< the CS188 arm of 60 units is 12 cm
    double bodyKg = 0.9;           ///< body, board, battery, the arm servo
    double payloadKg = 0;          ///< extra mass on the body (a lab exercise: when do the servos stall?)
    double armLinkKg = 0.03;
    double handServoKg = 0.055;  ///< e-Manual: AX-12A 54.6 g
    double handLinkKg = 0.02;
};

struct JointLoads {
    double armNm;   ///< torque on the arm joint from outside, positive towards a larger arm angle
    double handNm;  ///< likewise for the hand joint
    bool contact;
};

/** Rolling resistance of the rear wheels on a surface (carpet 0.1, table 0.02, snow 0.3). */
double rollingResistance(core::SurfaceKind kind);

/**
 * The external torques on both joints at angles `q`; `push` is 1 while the tip pushes the body forward, -1 while
 * it pulls it back, 0 while the body stands.
 */
JointLoads labCrawlerLoads(const core::CrawlerGeometry& g, const core::Surface& surface, const LabCrawlerMasses& m,
                           core::JointAngles q, int push);

}  // namespace firmware
}  // namespace crawlerlab
