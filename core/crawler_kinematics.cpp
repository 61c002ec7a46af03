// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/crawler_kinematics.h"

#include <math.h>

namespace crawlerlab {
namespace core {

namespace {
const Value kPi = 3.14159265359f;

// Zero-mean encoder noise in counts.
Value encoderNoise(const CrawlerEncoder& e, Rng& rng) {
    switch (e.noise) {
    case EncoderNoise::None: return 0;
    case EncoderNoise::Uniform: return e.noiseAmplitude * (2 * rng.uniform() - 1);
    case EncoderNoise::Gaussian: {
        // Irwin-Hall: four uniforms have mean 2 and variance 4/12, so
        // (sum - 2) * sqrt(3) has variance 1. Bounded, cheap on the ATmega32.
        Value sum = 0;
        for (int i = 0; i < 4; ++i) sum += rng.uniform();
        return e.noiseAmplitude * (sum - 2) * 1.73205081f;
    }
    }
    return 0;
}

int32_t encoderCounts(const CrawlerEncoder& e, Value x) {
    return static_cast<int32_t>(floorf(x * e.countsPerUnit));
}

Point worldPoint(Point body, Value bodyX, Value pitch) {
    Point p = rotatePoint(body, pitch);
    p.x += bodyX;
    return p;
}

}  // namespace

CrawlerPose crawlerPoseAt(const CrawlerConfig& config, JointAngles q, Value bodyX) {
    const CrawlerGeometry& g = config.geometry;
    const Value depth = groundDepth(config.surface);
    const Point tip = tipInBody(g, q);
    CrawlerPose pose;
    pose.joints = q;
    pose.bodyX = bodyX;
    pose.pitch = contactPitch(tip, depth);
    // The tip counts as touching when it stands on the ground line, within float noise.
    pose.contact = tip.z <= -depth + 1e-4f * (g.armLength + g.handLength);
    const Point origin = {0, 0}, front = {g.bodyLength, 0}, frontTop = {g.bodyLength, g.bodyHeight},
                rearTop = {0, g.bodyHeight};
    pose.rearWheel = worldPoint(origin, bodyX, pose.pitch);
    pose.frontBottom = worldPoint(front, bodyX, pose.pitch);
    pose.frontTop = worldPoint(frontTop, bodyX, pose.pitch);
    pose.rearTop = worldPoint(rearTop, bodyX, pose.pitch);
    pose.mount = worldPoint(g.mount, bodyX, pose.pitch);
    pose.elbow = worldPoint(elbowInBody(g, q), bodyX, pose.pitch);
    pose.tip = worldPoint(tip, bodyX, pose.pitch);
    return pose;
}

CrawlerEncoder exactEncoder() {
    CrawlerEncoder e = {1, false, EncoderNoise::None, 0, 1};
    return e;
}

CrawlerConfig cs188Crawler() {
    CrawlerConfig c;
    // crawler.py: robotWidth 80, robotHeight 40, armLength 60, handLength 40;
    // the arm joint is the body's top front corner (x + robotWidth, y + robotHeight).
    c.geometry.armLength = 60;
    c.geometry.handLength = 40;
    c.geometry.bodyLength = 80;
    c.geometry.bodyHeight = 40;
    c.geometry.mount.x = 80;
    c.geometry.mount.z = 40;
    c.geometry.armMin = -kPi / 6;
    c.geometry.armMax = kPi / 6;
    c.geometry.handMin = -5 * kPi / 6;
    c.geometry.handMax = 0;
    c.geometry.handRelativeToArm = false;  // crawler.py adds sin(handAngle), not sin(arm + hand)
    c.geometry.rows = 9;
    c.geometry.cols = 13;
    c.surface = carpetSurface();
    c.encoder = exactEncoder();
    c.subSteps = 1;
    c.start = 4 * 13 + 6;  // nArmStates // 2, nHandStates // 2
    return c;
}

CrawlerConfig robotCrawler(int32_t rows, int32_t cols, const Surface& surface) {
    CrawlerConfig c = cs188Crawler();
    c.geometry.rows = rows;
    c.geometry.cols = cols;
    c.surface = surface;
    c.subSteps = kRobotSubSteps;
    c.start = (rows / 2) * cols + cols / 2;
    return c;
}

void resetCrawler(const CrawlerConfig& config, CrawlerState& state) {
    state.cell = config.start;
    state.bodyX = 0;
    state.counts = 0;
    state.rng.reseed(config.encoder.seed);
}

StateId crawlerNeighbour(const CrawlerConfig& config, StateId s, int action) {
    const CrawlerGeometry& g = config.geometry;
    if (s < 0 || s >= stateCount(config) || action < 0 || action >= kActionCount) return kNoState;
    const int32_t r = s / g.cols + actionRowDelta(action);
    const int32_t c = s % g.cols + actionColDelta(action);
    if (r < 0 || r >= g.rows || c < 0 || c >= g.cols) return kNoState;
    return r * g.cols + c;
}

ActionMask availableActions(const CrawlerConfig& config, StateId s) {
    ActionMask mask = 0;
    for (int a = 0; a < kActionCount; ++a)
        if (crawlerNeighbour(config, s, a) != kNoState) mask |= actionBit(a);
    return mask;
}

int32_t stateActionPairs(const CrawlerConfig& config) {
    int32_t n = 0;
    for (StateId s = 0; s < stateCount(config); ++s) n += actionCount(availableActions(config, s));
    return n;
}

Value moveDisplacement(const CrawlerConfig& config, StateId s, int action, Value t) {
    const StateId next = crawlerNeighbour(config, s, action);
    if (next == kNoState || t <= 0) return 0;
    if (t > 1) t = 1;
    const JointAngles from = cellAngles(config.geometry, s);
    const JointAngles to = cellAngles(config.geometry, next);
    const int32_t n = config.subSteps > 0 ? config.subSteps : 1;
    Value total = 0;
    for (int32_t k = 0; k < n; ++k) {
        const Value u0 = static_cast<Value>(k) / static_cast<Value>(n);
        if (u0 >= t) break;
        Value u1 = static_cast<Value>(k + 1) / static_cast<Value>(n);
        if (u1 > t) u1 = t;
        total +=
            subMoveDisplacement(config.geometry, config.surface, lerpAngles(from, to, u0), lerpAngles(from, to, u1));
    }
    return total;
}

CrawlerStep crawlerStep(const CrawlerConfig& config, CrawlerState& state, int action) {
    CrawlerStep step = {crawlerNeighbour(config, state.cell, action), 0, 0};
    if (step.next == kNoState) return step;
    const CrawlerEncoder& e = config.encoder;
    step.displacement = moveDisplacement(config, state.cell, action);
    state.bodyX += step.displacement;
    state.cell = step.next;
    if (e.wholeCounts) {
        const int32_t counts = encoderCounts(e, state.bodyX);
        step.reward = static_cast<Value>(counts - state.counts);
        state.counts = counts;
    } else {
        step.reward = step.displacement * e.countsPerUnit;
        state.counts = encoderCounts(e, state.bodyX);
    }
    step.reward += encoderNoise(e, state.rng);
    return step;
}

CrawlerPose crawlerPose(const CrawlerConfig& config, StateId s, Value bodyX) {
    return crawlerPoseAt(config, cellAngles(config.geometry, s), bodyX);
}

CrawlerPose crawlerMovePose(const CrawlerConfig& config, StateId s, int action, Value bodyX, Value t) {
    const StateId next = crawlerNeighbour(config, s, action);
    if (next == kNoState) return crawlerPose(config, s, bodyX);
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    const JointAngles q = lerpAngles(cellAngles(config.geometry, s), cellAngles(config.geometry, next), t);
    return crawlerPoseAt(config, q, bodyX + moveDisplacement(config, s, action, t));
}

void tabulateCrawlerRewards(const CrawlerConfig& config, Value* rewards) {
    for (StateId s = 0; s < stateCount(config); ++s)
        for (int a = 0; a < kActionCount; ++a)
            rewards[s * kActionCount + a] = moveDisplacement(config, s, a) * config.encoder.countsPerUnit;
}

GridWorld crawlerGridWorld(const CrawlerConfig& config, const Value* rewards) {
    GridWorld w = {config.geometry.rows, config.geometry.cols, nullptr, rewards, nullptr, nullptr, 0, nullptr, 0,
                   EdgeRule::Block,      config.start};
    return w;
}

}  // namespace core
}  // namespace crawlerlab
