// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The lesson's robot stages (lesson_robot_stages.h) on their own, on the X server of a projector's 1024x768 with
// a window manager (on_x_display.sh), in English and German: the window as crawlerlab starts, then the virtual
// robot from the panel, its walk, its tables and counter, and remote mode with Q-learning. At every stage the
// window's frame is on the screen and a screenshot is written to $CRAWLERLAB_LESSON_SHOTS (a temporary folder
// without it).
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QScreen>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <algorithm>
#include <memory>

#include "app/gui/run/setup_panel.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/window_settings.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "lesson_robot_stages.h"
#include "sdk/translation.h"

namespace crawlerlab::gui::testing {
namespace {

class LessonRobot : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        language = QString::fromLatin1(GetParam());
        ASSERT_EQ(installTranslations(language), language);
        const QString given = qEnvironmentVariable("CRAWLERLAB_LESSON_SHOTS");
        shots = given.isEmpty() ? scratch.path() : given;
        ASSERT_TRUE(QDir().mkpath(shots));
        // As at a first start: no layout saved by an earlier window (the other GUI tests' are 1280 wide).
        forgetWindowLayout();
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        window = std::make_unique<MainWindow>(*session);
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
        window->resize(window->defaultSize());
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        window->activateWindow();
        startFrame = window->frameGeometry().size();
    }
    void TearDown() override {
        window.reset();
        session.reset();
        removeTranslations();
    }
    void shoot(const QString& stage, QWidget* widget) {
        QApplication::processEvents();
        window->refreshNow();
        QApplication::processEvents();
        // The robot stages never widen or heighten the window beyond the projector, or beyond what it was at the
        // start (that the start fits is the lesson test's check).
        const QSize frame = window->frameGeometry().size();
        EXPECT_LE(frame.width(), std::max(1024, startFrame.width())) << stage.toStdString();
        EXPECT_LE(frame.height(), std::max(768, startFrame.height())) << stage.toStdString();
        const QPixmap picture = (widget ? widget : window.get())->grab();
        EXPECT_TRUE(picture.save(QDir(shots).filePath(QStringLiteral("%1-robot-%2-%3.png")
                                                          .arg(language)
                                                          .arg(++stageNumber, 2, 10, QLatin1Char('0'))
                                                          .arg(stage))));
    }

    QString language;
    QTemporaryDir scratch;
    QString shots;
    int stageNumber = 0;
    QSize startFrame;
    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};
}  // namespace

TEST_P(LessonRobot, TheRobotStagesWorkWithRealKeysAndClicks) {
    ASSERT_EQ(window->screen()->geometry().size(), QSize(1024, 768)) << "the test's screen is the projector's";
    QElapsedTimer clock;
    clock.start();
    playRobotStages(*window, *session, [this](const QString& stage, QWidget* widget) { shoot(stage, widget); });
    std::printf("[%s] the robot stages took %.1f s\n", GetParam(), clock.elapsed() / 1000.0);
}

INSTANTIATE_TEST_SUITE_P(Languages, LessonRobot, ::testing::Values("en", "de"));

}  // namespace crawlerlab::gui::testing
