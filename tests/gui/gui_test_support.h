// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A window on the in-tree plugins, started as `crawlerlab` starts with no arguments, shown at 1280x800.
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QStringList>
#include <QThread>
#include <functional>
#include <memory>

#include "app/gui/session/learning_session.h"
#include "app/gui/window/main_window.h"

namespace crawlerlab::gui::testing {

/** The command line a process was started with, one argument per entry (Linux). */
inline QStringList commandLineOf(qint64 pid) {
    QFile file(QStringLiteral("/proc/%1/cmdline").arg(pid));
    if (!file.open(QIODevice::ReadOnly)) return {};
    QStringList arguments;
    for (const QByteArray& part : file.readAll().split('\0'))
        if (!part.isEmpty()) arguments << QString::fromLocal8Bit(part);
    return arguments;
}

inline QString inTreePluginDir() {
    return QStringLiteral(CRAWLERLAB_PLUGIN_DIR);
}

/** Turns the event loop until `done` or `timeoutMs`; returns `done()`. */
inline bool processUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < timeoutMs) {
        QApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
    return done();
}

/** Turns the event loop for `ms` milliseconds. */
inline void processFor(int ms) {
    processUntil([] { return false; }, ms);
}

class GuiTest : public ::testing::Test {
protected:
    void SetUp() override {
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        ASSERT_TRUE(session->registry().environmentPlugin(QStringLiteral("gridworld")));
        window = std::make_unique<MainWindow>(*session);
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
        window->resize(1280, 800);
        window->show();
        QApplication::processEvents();
    }
    void TearDown() override {
        window.reset();
        session.reset();
    }

    Runner& runner() { return session->runner(); }
    /** Waits until the runner is idle and the window has drawn its last snapshot. */
    void settle() {
        ASSERT_TRUE(processUntil([this] { return !runner().isRunning(); }, 10000));
        window->refreshNow();
        QApplication::processEvents();
    }

    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};

/**
 * The crashing session of the autosave test, run in a process of its own (autosave_test.cpp): edits the
 * world file `folder`/crashed.world.json, autosaves into `folder`/autosave, and waits to be killed.
 */
int editUntilKilled(const QString& folder);

}  // namespace crawlerlab::gui::testing
