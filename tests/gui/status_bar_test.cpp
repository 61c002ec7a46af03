// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The status bar tells what was done last: a robot that does not answer is said once (the robot panel keeps
// saying it while it retries), and what the teacher does next replaces it.
#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/world/world_document.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {
namespace {

TEST_F(GuiTest, AFailedRobotConnectIsToldOnceAndLaterActionsReplaceIt) {
    QTemporaryDir dir;
    RobotPanel* panel = window->robotPanel();
    // Retries every 50 ms instead of two seconds: many retries in a short test.
    panel->setRefreshInterval(50);
    window->robotLinkDock()->show();
    window->robotLinkDock()->raise();
    int told = 0;
    QObject::connect(panel, &RobotPanel::message, [&](const QString& text) {
        if (text.startsWith(QStringLiteral("Connecting failed"))) ++told;
    });
    QLineEdit* portEdit = panel->portBox()->lineEdit();
    portEdit->clear();
    QTest::keyClicks(portEdit, dir.filePath(QStringLiteral("no-robot-here")));
    QPushButton* connect = nullptr;
    for (QPushButton* b : panel->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Connect")) connect = b;
    ASSERT_TRUE(connect);
    QTest::mouseClick(connect, Qt::LeftButton);
    QStatusBar* status = window->statusBar();
    ASSERT_TRUE(processUntil([&] { return status->currentMessage().startsWith("Connecting failed"); }, 10000))
        << status->currentMessage().toStdString();

    // Run and Pause (Space twice) and a world opened replace it, and it does not come back while the panel retries.
    QTest::keyClick(window.get(), Qt::Key_Space);
    EXPECT_TRUE(status->currentMessage().startsWith("Running")) << status->currentMessage().toStdString();
    QTest::keyClick(window.get(), Qt::Key_Space);
    settle();
    processFor(500);
    EXPECT_EQ(status->currentMessage(), QStringLiteral("Paused"));
    ASSERT_TRUE(window->openWorld(QStringLiteral("preset:cliff")));
    EXPECT_TRUE(status->currentMessage().startsWith("World preset:cliff loaded"))
        << status->currentMessage().toStdString();
    processFor(800);
    EXPECT_TRUE(status->currentMessage().startsWith("World preset:cliff loaded"))
        << status->currentMessage().toStdString();
    EXPECT_EQ(told, 1) << "the same failure, told again at every retry";

    // Connect clicked again is a new attempt: its failure is told again.
    QTest::mouseClick(connect, Qt::LeftButton);
    ASSERT_TRUE(processUntil([&] { return told == 2; }, 10000));
}

}  // namespace
}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

// A rename, and its undo, change no reward: the status bar says what did change.
TEST_F(GuiTest, UndoingARenameDoesNotReportARewardChange) {
    window->worldDocument()->setName(QStringLiteral("Class rough 1"));
    settle();
    EXPECT_FALSE(window->statusBar()->currentMessage().contains(QStringLiteral("Reward")))
        << window->statusBar()->currentMessage().toStdString();
    window->worldDocument()->undoStack()->undo();
    settle();
    const QString said = window->statusBar()->currentMessage();
    EXPECT_FALSE(said.contains(QStringLiteral("Reward"))) << said.toStdString();
    EXPECT_TRUE(said.contains(QStringLiteral("name"))) << said.toStdString();
    // A reward edit still says so.
    window->worldDocument()->setReward(1, 1, core::Up, 3);
    settle();
    EXPECT_TRUE(window->statusBar()->currentMessage().startsWith(QStringLiteral("Reward changed")));
}

}  // namespace crawlerlab::gui::testing
