// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// GoogleTest with a QApplication. Without a display the widgets render on the
// offscreen platform, which grab() and painting treat like a real screen;
// it must be set before the QApplication exists, also for gtest_discover_tests.
#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>
#include <cstdlib>

#include "gui_test_support.h"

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
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
