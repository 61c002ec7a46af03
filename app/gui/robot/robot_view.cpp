// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/robot/robot_view.h"

#include <QLocale>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "sdk/painting/crawler_painter.h"

namespace crawlerlab::gui {

namespace {
// The action that moves the joints from `from` to `to`: a crawler move changes one joint by one bucket,
// so the grid neighbour names it.
int moveBetween(core::StateId from, core::StateId to, int cols) {
    if (cols <= 0 || from < 0 || to < 0) return -1;
    const int dr = to / cols - from / cols, dc = to % cols - from % cols;
    for (int a = 0; a < core::kActionCount; ++a)
        if (core::actionRowDelta(a) == dr && core::actionColDelta(a) == dc) return a;
    return -1;
}
}  // namespace

RobotView::RobotView(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(
        tr("The crawler in side view (x forward, z up): body, arm, hand and the tip (magenta when it "
           "touches the ground and pushes). The counter shows the distance travelled."));
    moveClock_.start();
}

double RobotView::bodyXOf(const RunSnapshot& snapshot) const {
    // The reward of a crawler step is its encoder's count of the body's travel, so the run's cumulative
    // reward, divided by counts per unit, is where the body is (exact without encoder noise).
    const CrawlerScene unit = animation_->scene(snapshot.state, -1, 1.0, 0);
    const double countsPerUnit = unit.distance != 0 ? unit.counts / unit.distance : 1.0;
    return countsPerUnit != 0 ? snapshot.cumulative / countsPerUnit : 0.0;
}

void RobotView::showSnapshot(const EnvironmentAnimation* animation, const RunSnapshot& snapshot, int cols) {
    const bool changedRun = animation != animation_ || snapshot.steps < steps_;
    animation_ = animation;
    if (!animation_ || snapshot.state == core::kNoState) {
        state_ = snapshot.state;
        steps_ = snapshot.steps;
        update();
        return;
    }
    if (changedRun || steps_ < 0) {
        from_ = state_ = snapshot.state;
        action_ = -1;
        fromX_ = toX_ = bodyXOf(snapshot);
    } else if (snapshot.steps == steps_ + 1 && snapshot.state != state_) {
        // One step: replay it as a move from where the last one ended.
        from_ = state_;
        action_ = moveBetween(from_, snapshot.state, cols);
        toX_ = bodyXOf(snapshot);
        fromX_ = toX_ - (action_ >= 0 ? animation_->displacement(from_, action_) : 0.0);
        state_ = snapshot.state;
        endPainted_ = false;
        moveClock_.restart();
    } else if (snapshot.steps != steps_) {
        // Many steps in one frame (full speed): no single move to replay; the robot stands in the new state.
        from_ = state_ = snapshot.state;
        action_ = -1;
        fromX_ = toX_ = bodyXOf(snapshot);
    }
    steps_ = snapshot.steps;
    update();
}

void RobotView::setEarlierSteps(long long steps) {
    if (steps == earlierSteps_) return;
    earlierSteps_ = steps;
    update();
}

QString RobotView::caption() const {
    // The run's step as the run controls count it (a reopened session goes on from its saved step), grouped.
    return tr("step %1").arg(QLocale().toString(std::max(0LL, steps_) + earlierSteps_));
}

double RobotView::fraction() const {
    if (action_ < 0) return 1;
    return std::fmin(1.0, moveClock_.elapsed() / static_cast<double>(moveDurationMs()));
}

CrawlerScene RobotView::sceneShiftedBy(double shift) const {
    if (!animation_ || from_ == core::kNoState) return CrawlerScene();
    const double t = fraction();
    // Where the counted reward puts the body, so the robot and the distance counter agree after every move.
    const bool standing = action_ < 0 || t >= 1;
    const auto at = [&](double x) {
        return standing ? animation_->scene(state_, -1, toX_ - x, 0) : animation_->scene(from_, action_, fromX_ - x, t);
    };
    CrawlerScene scene = at(shift);
    if (shift != 0) {
        const CrawlerScene real = at(0);
        scene.distance = real.distance;
        scene.counts = real.counts;
    }
    return scene;
}

void RobotView::paintEvent(QPaintEvent*) {
    ++paintCount_;
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Base));
    if (!animation_ || from_ == core::kNoState) {
        QFont font = painter.font();
        font.setPixelSize(16);
        painter.setFont(font);
        painter.setPen(palette().color(QPalette::Text));
        painter.drawText(rect().adjusted(16, 16, -16, -16), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("This environment has no robot to draw. The reward-table crawler and the kinematic "
                            "crawler (Environment: Kind) are drawn here as they learn."));
        return;
    }
    if (fraction() >= 1) endPainted_ = true;
    // A body millions of lengths out is posed near 0 (a float pose there has lost its shape) on a ruler that
    // still reads its x.
    const double offset = CrawlerPainter::rulerOffsetFor(toX_, currentScene().extent);
    const CrawlerScene scene = sceneShiftedBy(offset);
    const QRectF target = rect();
    painter.setRenderHint(QPainter::Antialiasing);
    CrawlerPainter::paint(painter, scene, target, caption(), offset);
    paintedTip_ = CrawlerPainter::worldToView(scene, target).map(QPointF(scene.pose.tip.x, scene.pose.tip.z));
}

}  // namespace crawlerlab::gui
