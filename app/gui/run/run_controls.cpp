// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/run_controls.h"

#include <QAction>
#include <QBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QToolButton>

namespace crawlerlab::gui {

namespace {
const int kMaximumDelayMs = 1000;
const int kDefaultDelayMs = 100;  // ten steps a second: slow enough to follow the arrows change
}  // namespace

RunControls::RunControls(QWidget* parent)
    : QWidget(parent),
      next_(makeAction(tr("&Next iteration"), Qt::Key_N, tr("One learning step (one action and one sweep)"))),
      run_(makeAction(tr("&Run"), Qt::Key_Space, tr("Run with the delay set on the slider; Space again pauses"))),
      fullSpeed_(makeAction(tr("&Full speed"), Qt::Key_F, tr("Run as fast as the computer can"))),
      pause_(makeAction(tr("&Pause"), Qt::Key_P, tr("Stop after the step in progress"))),
      reset_(makeAction(tr("Rese&t"), Qt::Key_R, tr("Forget what was learned and start over with the seed"))),
      delay_(new QSlider(Qt::Horizontal, this)),
      delayText_(new QLabel(this)),
      steps_(new QLabel(this)),
      episodes_(new QLabel(this)) {
    // Two rows: the buttons, then the delay and the counters; one row would widen the window past 1280
    // pixels once the editor and robot docks sit beside the table.
    auto* rows = new QVBoxLayout(this);
    rows->setContentsMargins(0, 0, 0, 0);
    auto* buttons = new QHBoxLayout;
    rows->addLayout(buttons);
    auto* layout = new QHBoxLayout;
    rows->addLayout(layout);
    for (QAction* action : actions()) {
        auto* button = new QToolButton(this);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        button->setFocusPolicy(Qt::NoFocus);  // Space belongs to the Run shortcut, not to a focused button
        buttons->addWidget(button);
    }
    buttons->addStretch(1);
    auto* delayLabel = new QLabel(tr("Delay"), this);
    delay_->setRange(0, kMaximumDelayMs);
    delay_->setSingleStep(10);
    delay_->setPageStep(100);
    delay_->setValue(kDefaultDelayMs);
    delay_->setMinimumWidth(140);
    delay_->setToolTip(tr("Pause between two steps of a timed run, 0 to 1000 ms"));
    delayLabel->setBuddy(delay_);
    delayText_->setMinimumWidth(delayText_->fontMetrics().horizontalAdvance(tr("%1 ms").arg(1000)) + 4);
    connect(delay_, &QSlider::valueChanged, this, [this](int ms) {
        delayText_->setText(tr("%1 ms").arg(ms));
        emit delayChanged(ms);
    });
    delayText_->setText(tr("%1 ms").arg(delay_->value()));
    layout->addWidget(delayLabel);
    layout->addWidget(delay_);
    layout->addWidget(delayText_);
    layout->addStretch(1);
    QFont counterFont = steps_->font();
    counterFont.setBold(true);
    counterFont.setPointSizeF(counterFont.pointSizeF() * 1.2);
    steps_->setFont(counterFont);
    episodes_->setFont(counterFont);
    layout->addWidget(steps_);
    layout->addSpacing(12);
    layout->addWidget(episodes_);
    showCounters(0, 0);
    setRunning(false);
}

QAction* RunControls::makeAction(const QString& text, const QKeySequence& shortcut, const QString& help) {
    auto* action = new QAction(text, this);
    action->setShortcut(shortcut);
    // The whole window hears the shortcut, whichever panel has the focus.
    action->setShortcutContext(Qt::WindowShortcut);
    action->setToolTip(tr("%1 (%2)").arg(help, shortcut.toString(QKeySequence::NativeText)));
    action->setStatusTip(help);
    return action;
}

QList<QAction*> RunControls::actions() const {
    return {next_, run_, fullSpeed_, pause_, reset_};
}

int RunControls::delayMs() const {
    return delay_->value();
}
void RunControls::setDelayMs(int delayMs) {
    delay_->setValue(delayMs);
}

void RunControls::setRunning(bool running) {
    running_ = running;
    next_->setEnabled(!running);
    fullSpeed_->setEnabled(!running);
    pause_->setEnabled(running);
}

void RunControls::showCounters(long long steps, long long episodes) {
    steps_->setText(tr("Step %1").arg(steps));
    episodes_->setText(tr("Episode %1").arg(episodes));
}

QString RunControls::stepText() const {
    return steps_->text();
}
QString RunControls::episodeText() const {
    return episodes_->text();
}

}  // namespace crawlerlab::gui
