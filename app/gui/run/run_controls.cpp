// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/run_controls.h"

#include <QAction>
#include <QBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSlider>
#include <QToolButton>

#include "app/gui/run/flow_layout.h"

namespace crawlerlab::gui {

namespace {
const int kMaximumDelayMs = 1000;
const int kDefaultDelayMs = 100;  // ten steps a second: slow enough to follow the arrows change
// The counters are sized for this many steps, so a long run does not widen them (and move the rows) as it grows.
const long long kCounterRoom = 999999999;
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
    auto* flow = new FlowLayout(this);
    for (QAction* action : actions()) {
        auto* button = new QToolButton(this);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        button->setFocusPolicy(Qt::NoFocus);  // Space belongs to the Run shortcut, not to a focused button
        flow->addWidget(button);
    }
    // The delay and its value stay together on one row.
    auto* delayGroup = new QWidget(this);
    auto* delayLayout = new QHBoxLayout(delayGroup);
    delayLayout->setContentsMargins(0, 0, 0, 0);
    auto* delayLabel = new QLabel(tr("Delay"), delayGroup);
    delay_->setParent(delayGroup);
    delay_->setRange(0, kMaximumDelayMs);
    delay_->setSingleStep(10);
    delay_->setPageStep(100);
    delay_->setValue(kDefaultDelayMs);
    delay_->setMinimumWidth(110);
    delay_->setToolTip(tr("Pause between two steps of a timed run, 0 to 1000 ms"));
    delay_->setFocusPolicy(Qt::ClickFocus);  // not in the way of the run keys
    delayLabel->setBuddy(delay_);
    delayText_->setParent(delayGroup);
    delayText_->setMinimumWidth(delayText_->fontMetrics().horizontalAdvance(tr("%1 ms").arg(1000)) + 4);
    connect(delay_, &QSlider::valueChanged, this, [this](int ms) {
        delayText_->setText(tr("%1 ms").arg(ms));
        emit delayChanged(ms);
    });
    delayText_->setText(tr("%1 ms").arg(delay_->value()));
    delayLayout->addWidget(delayLabel);
    delayLayout->addWidget(delay_);
    delayLayout->addWidget(delayText_);
    flow->addWidget(delayGroup);
    QFont counterFont = steps_->font();
    counterFont.setBold(true);
    counterFont.setPointSizeF(counterFont.pointSizeF() * 1.2);
    for (QLabel* counter : {steps_, episodes_}) {
        counter->setFont(counterFont);
        flow->addWidget(counter);
    }
    steps_->setObjectName(QStringLiteral("stepCounter"));
    episodes_->setObjectName(QStringLiteral("episodeCounter"));
    const QFontMetrics counterMetrics(counterFont);
    steps_->setMinimumWidth(counterMetrics.horizontalAdvance(tr("Step %1").arg(QLocale().toString(kCounterRoom))) + 4);
    episodes_->setMinimumWidth(
        counterMetrics.horizontalAdvance(tr("Episode %1").arg(QLocale().toString(kCounterRoom / 1000))) + 4);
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

void RunControls::setRunning(bool running, bool fullSpeed) {
    running_ = running;
    next_->setEnabled(!running);
    next_->setProperty(unavailableProperty(), running ? tr("learning runs; Pause (P) first") : QString());
    // From a run with a delay, Full speed goes faster without a pause in between.
    fullSpeed_->setEnabled(!(running && fullSpeed));
    fullSpeed_->setProperty(unavailableProperty(),
                            running && fullSpeed ? tr("it runs at full speed already") : QString());
    pause_->setEnabled(running);
    pause_->setProperty(unavailableProperty(), running ? QString() : tr("nothing is running"));
}

void RunControls::showCounters(long long steps, long long episodes) {
    // Digits grouped as the language writes them: 51,183,207 is read at a glance, 51183207 is not.
    steps_->setText(tr("Step %1").arg(QLocale().toString(steps)));
    episodes_->setText(tr("Episode %1").arg(QLocale().toString(episodes)));
}

QString RunControls::stepText() const {
    return steps_->text();
}
QString RunControls::episodeText() const {
    return episodes_->text();
}

}  // namespace crawlerlab::gui
