// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot view: the environment's animation (EnvironmentAnimation) drawn
// with the sdk's CrawlerPainter, the joints moving smoothly from the previous
// state to the current one over a few frames, with the distance counter.
// With no animation (a grid world) it shows a note instead of a robot.
#include <QElapsedTimer>
#include <QWidget>

#include "sdk/plugin/environment_animation.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

class RobotView : public QWidget {
    Q_OBJECT

public:
    explicit RobotView(QWidget* parent = nullptr);

    /**
     * Shows `snapshot` of a run whose environment animates with `animation`
     * (null: no robot; it must stay valid until the next call) on a grid of
     * `cols` columns. One new step
     * is replayed as a move; several at once (full speed) jump to the new pose.
     */
    void showSnapshot(const EnvironmentAnimation* animation, const RunSnapshot& snapshot, int cols);

    /** Steps counted before this run began (a reopened session's), added to the step the caption shows. */
    void setEarlierSteps(long long steps);
    /** The caption under the counter: "step 22,235,382". */
    QString caption() const;

    bool hasAnimation() const { return animation_ != nullptr; }
    /** The scene as painted now (with the move's interpolation). */
    CrawlerScene currentScene() const { return sceneShiftedBy(0); }
    /** Where the arm's tip was painted last, in widget pixels. */
    QPointF paintedTip() const { return paintedTip_; }
    long long paintCount() const { return paintCount_; }
    /** A replayed move is still under way: the window repaints every frame until it ends. */
    bool isMoving() const { return animation_ && action_ >= 0 && !endPainted_; }
    /** How long a replayed move takes on screen. */
    static int moveDurationMs() { return 160; }

    QSize sizeHint() const override { return {560, 320}; }
    QSize minimumSizeHint() const override { return {240, 160}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double fraction() const;
    double bodyXOf(const RunSnapshot& snapshot) const;
    /** The current scene with the body `shift` further back (its counter still says where it is). */
    CrawlerScene sceneShiftedBy(double shift) const;

    const EnvironmentAnimation* animation_ = nullptr;
    core::StateId from_ = core::kNoState;  // where the move shown began
    int action_ = -1;                      // the move shown; -1 standing
    double fromX_ = 0;
    double toX_ = 0;
    bool endPainted_ = true;  // the move's last pose (t = 1) was painted
    core::StateId state_ = core::kNoState;
    long long steps_ = -1;
    long long earlierSteps_ = 0;
    QElapsedTimer moveClock_;
    QPointF paintedTip_;
    long long paintCount_ = 0;
};

}  // namespace crawlerlab::gui
