// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/stuck_call_watch.h"

#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

void StuckCallWatch::look() {
    const plugin_calls::LiveCall& live = runner_.liveCall();
    const bool inCall = live.inCall.load(std::memory_order_acquire);
    const std::uint32_t sequence = live.sequence.load(std::memory_order_relaxed);
    if (inCall && inCall_ && sequence == sequence_) return;  // the same call as at the last look
    inCall_ = inCall;
    sequence_ = sequence;
    steps_ = live.step.load(std::memory_order_relaxed);
    function_ = live.function.load(std::memory_order_relaxed);
    agent_ = live.agent.load(std::memory_order_relaxed);
    since_.start();
    aside_ = Aside::None;
}

bool StuckCallWatch::isStuck() const {
    return inCall_ && since_.isValid() && since_.elapsed() >= kStuckAfterMs;
}

int StuckCallWatch::stuckSeconds() const {
    return isStuck() ? static_cast<int>(since_.elapsed() / 1000) : 0;
}

void StuckCallWatch::setNames(const QString& agentId, const QString& environmentId, double timeLimitSeconds) {
    agentId_ = agentId;
    environmentId_ = environmentId;
    timeLimit_ = timeLimitSeconds;
}

QString StuckCallWatch::note() const {
    if (!isStuck()) return QString();
    const QString who = agent_ ? tr("The agent %1").arg(agentId_) : tr("The environment %1").arg(environmentId_);
    QString text = tr("%1 has not returned from %2() for %3 s").arg(who, QLatin1String(function_)).arg(stuckSeconds());
    if (agent_ && timeLimit_ > 0) text += QLatin1Char(' ') + tr("(its time limit: %L1 s)").arg(timeLimit_);
    switch (aside_) {
    case Aside::None: return tr("%1; the run goes on when it returns").arg(text);
    case Aside::PauseWaits: return tr("%1; the run pauses when it returns").arg(text);
    case Aside::Refused: return tr("%1; Reset and a new run are refused until it returns").arg(text);
    }
    return text;
}

}  // namespace crawlerlab::gui
