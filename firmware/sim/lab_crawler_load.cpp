// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/lab_crawler_load.h"

#include <cmath>

namespace crawlerlab {
namespace firmware {

namespace {
const double kGravity = 9.81;
}

double rollingResistance(core::SurfaceKind kind) {
    switch (kind) {
    case core::SurfaceKind::Table: return 0.02;
    case core::SurfaceKind::Snow: return 0.3;
    default: return 0.1;
    }
}

JointLoads labCrawlerLoads(const core::CrawlerGeometry& g, const core::Surface& surface, const LabCrawlerMasses& m,
                           core::JointAngles q, int push) {
    const double depth = core::groundDepth(surface);
    const core::Point elbow = core::elbowInBody(g, q);
    const core::Point tip = core::tipInBody(g, q);
    // The body pitches nose up about the rear wheels when the tip is on the ground; every point turns with it.
    const double pitch = core::contactPitch(tip, static_cast<core::Value>(depth));
    auto world = [pitch](core::Point p) { return core::rotatePoint(p, static_cast<core::Value>(pitch)); };
    const core::Point mountW = world(g.mount), elbowW = world(elbow), tipW = world(tip);
    const core::Point comW = world(core::Point{g.bodyLength / 2, g.bodyHeight / 2});

    const double s = m.metersPerUnit;
    const double weight = (m.bodyKg + m.payloadKg + m.armLinkKg + m.handServoKg + m.handLinkKg) * kGravity;
    JointLoads loads{0, 0, core::tipGrounded(tip, static_cast<core::Value>(depth)) || pitch > 0};
    // The links' weight pulls each point down: a moment of -m g (x - x_joint) about a joint.
    const double armMidX = (mountW.x + elbowW.x) / 2, handMidX = (elbowW.x + tipW.x) / 2;
    loads.armNm = -kGravity * s *
                  (m.armLinkKg * (armMidX - mountW.x) + m.handServoKg * (elbowW.x - mountW.x) +
                   m.handLinkKg * (handMidX - mountW.x));
    loads.handNm = -kGravity * s * m.handLinkKg * (handMidX - elbowW.x);
    if (!loads.contact || tipW.x <= 0) return loads;
    // The ground's force on the tip: N up, and F along x while it moves the body against its wheels' resistance.
    const double normal = weight * comW.x / tipW.x;
    const double force = push * rollingResistance(surface.kind) * (weight - normal);
    auto moment = [&](core::Point joint) { return s * ((tipW.x - joint.x) * normal - (tipW.z - joint.z) * force); };
    loads.armNm += moment(mountW);
    loads.handNm += moment(elbowW);
    return loads;
}

}  // namespace firmware
}  // namespace crawlerlab
