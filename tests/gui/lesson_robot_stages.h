// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The lesson's robot stages, played on a shown main window with real clicks and keys (lesson_driver.h), for the
// lesson test and for lesson_robot_test.cpp: the virtual robot started from the robot panel (View → Robot link),
// walking, its R and V downloaded (the table's banner and the setup panel's note name the robot), its counter
// read; then remote mode: Q-learning with the counter exploration rule drives the same robot from the host, Run
// counts steps while the robot walks, Reset keeps the port, and the model-based nnapprox is refused with a
// visible reason. Each stage checks what a class sees and calls `shoot(stage, widget)` for its screenshot
// (widget null: the whole window). It expects a started window without unsaved world edits (choosing another
// kind would ask about them). Failures are gtest failures; the caller checks HasFatalFailure() after it.
#include <QString>
#include <functional>

class QWidget;

namespace crawlerlab::gui {
class LearningSession;
class MainWindow;
}  // namespace crawlerlab::gui

namespace crawlerlab::gui::testing {

using StageShooter = std::function<void(const QString& stage, QWidget* widget)>;

void playRobotStages(MainWindow& window, LearningSession& session, const StageShooter& shoot);

}  // namespace crawlerlab::gui::testing
