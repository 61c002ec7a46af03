// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// GoogleTest with a QApplication. Without a display the widgets render on the
// offscreen platform, which grab() and painting treat like a real screen;
// it must be set before the QApplication exists, also for gtest_discover_tests.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPointer>
#include <QStandardPaths>
#include <QTimer>
#include <cstdlib>

#include "gui_test_support.h"

namespace {
// A modal question that no test answers would hold the test until ctest's timeout, with nothing in the log to
// say why. After 30 s it fails the test that is running, names the dialog and what it asks, and closes it.
void watchForUnansweredDialogs(QApplication& application) {
    auto* timer = new QTimer(&application);
    auto* since = new QElapsedTimer;
    auto* seen = new QPointer<QWidget>;
    QObject::connect(timer, &QTimer::timeout, [since, seen] {
        QWidget* modal = QApplication::activeModalWidget();
        if (modal != seen->data()) {
            *seen = modal;
            since->start();
            return;
        }
        if (!modal || since->elapsed() < 30000) return;
        const auto* box = qobject_cast<QMessageBox*>(modal);
        ADD_FAILURE() << "a modal dialog stayed unanswered for 30 s: \"" << modal->objectName().toStdString() << "\", "
                      << modal->windowTitle().toStdString() << ": "
                      << (box ? box->text().toStdString() : std::string());
        if (auto* dialog = qobject_cast<QDialog*>(modal)) dialog->reject();
        since->start();
    });
    timer->start(500);
}
}  // namespace

int main(int argc, char** argv) {
    if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication application(argc, argv);
    // Autosaves of the test windows go to ~/.qttest, never into the user's own folder.
    QStandardPaths::setTestModeEnabled(true);
#if !defined(CRAWLERLAB_LESSON_TESTS) && !defined(CRAWLERLAB_SOAK_TESTS)
    // The crashing session of autosave_test.cpp: this binary started again, killed by the test.
    if (const char* folder = std::getenv("CRAWLERLAB_TEST_EDIT_UNTIL_KILLED"))
        return crawlerlab::gui::testing::editUntilKilled(QString::fromLocal8Bit(folder));
#endif
    watchForUnansweredDialogs(application);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
