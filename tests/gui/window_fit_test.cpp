// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window on a projector: its default layout fits 1024x768 with a window frame, in English and in German,
// and every combination of its docks fits 1280x800; at those sizes no label, button, combo box, spin box,
// title, tab or legend is cut. Measured on the real window: its minimum size as the window manager gets it
// (minimumSizeHint), then every visible widget's size against what its text needs.
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/window/error_banner.h"
#include "gui_test_support.h"
#include "layout_checks.h"
#include "sdk/plugin/script_agent.h"
#include "sdk/translation.h"

namespace crawlerlab::gui::testing {

namespace {
// A title bar and borders as desktops draw them around the window (GNOME's title bar is about 37 pixels, Openbox's
// 20); the window must fit the screen with them.
const QSize kFrame(8, 40);
const QSize kProjector(1024, 768);
const QSize kLaptop(1280, 800);

class WindowFit : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        ASSERT_EQ(installTranslations(QString::fromLatin1(GetParam())), QString::fromLatin1(GetParam()));
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        window = std::make_unique<MainWindow>(*session);
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
        window->show();
        QApplication::processEvents();
    }
    void TearDown() override {
        window.reset();
        session.reset();
        removeTranslations();
    }
    /** Lays the window out at `screen` less the frame and returns what is cut there. */
    QStringList clippedAt(const QSize& screen) {
        window->resize(screen - kFrame);
        for (int i = 0; i < 3; ++i) QApplication::processEvents();
        return clippedWidgets(*window);
    }
    void showDocks(unsigned mask) {
        const QList<QDockWidget*> docks = window->docks();
        for (int i = 0; i < docks.size(); ++i) docks[i]->setVisible(mask & (1u << i));
        QApplication::processEvents();
    }
    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};
}  // namespace

TEST_P(WindowFit, TheDefaultLayoutFitsAProjectorWithItsFrameAndCutsNothing) {
    const QSize minimum = window->minimumSizeHint();
    std::printf("[%s] default layout: minimum %dx%d\n", GetParam(), minimum.width(), minimum.height());
    EXPECT_LE(minimum.width() + kFrame.width(), kProjector.width());
    EXPECT_LE(minimum.height() + kFrame.height(), kProjector.height());
    EXPECT_EQ(window->defaultSize().boundedTo(kLaptop), window->defaultSize());
    // The editor and the robot view are open at the start, the robot link and the curves are not.
    EXPECT_TRUE(window->editorDock()->isVisible());
    EXPECT_TRUE(window->robotDock()->isVisible());
    EXPECT_FALSE(window->robotLinkDock()->isVisible());
    EXPECT_FALSE(window->curvesDock()->isVisible());
    const QStringList cut = clippedAt(kProjector);
    EXPECT_TRUE(cut.isEmpty()) << cut.join(QLatin1Char('\n')).toStdString();
}

TEST_P(WindowFit, EveryCombinationOfDocksFitsALaptopScreenAndCutsNothing) {
    const int docks = static_cast<int>(window->docks().size());
    for (unsigned mask = 0; mask < (1u << docks); ++mask) {
        showDocks(mask);
        const QSize minimum = window->minimumSizeHint();
        QStringList shown;
        for (int i = 0; i < docks; ++i)
            if (mask & (1u << i)) shown << window->docks()[i]->objectName();
        const std::string which =
            shown.isEmpty() ? std::string("no docks") : shown.join(QLatin1Char('+')).toStdString();
        std::printf("[%s] %s: minimum %dx%d\n", GetParam(), which.c_str(), minimum.width(), minimum.height());
        EXPECT_LE(minimum.width() + kFrame.width(), kLaptop.width()) << which;
        EXPECT_LE(minimum.height() + kFrame.height(), kLaptop.height()) << which;
        const QStringList cut = clippedAt(kLaptop);
        EXPECT_TRUE(cut.isEmpty()) << which << ":\n" << cut.join(QLatin1Char('\n')).toStdString();
    }
}

TEST_P(WindowFit, AFullSpeedRunNeverWidensTheWindow) {
    // The counters grow with the run; the window must not grow with them.
    const QSize before = window->minimumSizeHint();
    window->runCommands()->runFullSpeed();
    ASSERT_TRUE(processUntil([&] { return session->runner().snapshot().steps > 200000; }, 30000));
    window->runCommands()->pause();
    ASSERT_TRUE(processUntil([&] { return !session->runner().isRunning(); }, 10000));
    window->refreshNow();
    QApplication::processEvents();
    EXPECT_EQ(window->minimumSizeHint(), before);
    const QStringList cut = clippedAt(kProjector);
    EXPECT_TRUE(cut.isEmpty()) << cut.join(QLatin1Char('\n')).toStdString();
}

TEST_P(WindowFit, ABannerOrAPythonAgentNeverGrowsTheWindowBeyondAProjector) {
    // What a class gets wrong: a Python agent with a syntax error in a folder with a long path, whose traceback
    // has long unbroken lines, and an error message of many words. None of it may raise the window's minimum
    // size beyond the projector, nor widen or heighten a window laid out for it.
    QTemporaryDir dir(QDir::tempPath() + QStringLiteral("/a-folder-whose-name-is-long-enough-to-be-a-problem-XXXXXX"));
    ASSERT_TRUE(dir.isValid());
    const QString broken = dir.filePath(QStringLiteral("an_agent_with_a_rather_long_file_name_and_a_syntax_error.py"));
    QFile file(broken);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(
        "class Agent:\n    def act(self, s) return 0 + 1 + 2 + 3 + 4 + 5 + 6 + 7 + 8 + 9 + 10 + 11 + 12 + 13 + 14"
        "+ 15 + 16 + 17 + 18 + 19 + 20 + 21 + 22 + 23 + 24 + 25 + 26 + 27 + 28 + 29 + 30\n");
    file.close();
    const QSize fitted = kProjector - kFrame;
    window->resize(fitted);
    QApplication::processEvents();
    const auto fitsTheProjector = [&](const char* after) {
        for (int i = 0; i < 3; ++i) QApplication::processEvents();
        const QSize minimum = window->minimumSizeHint();
        EXPECT_LE(minimum.width(), fitted.width()) << after;
        EXPECT_LE(minimum.height(), fitted.height()) << after;
        EXPECT_LE(window->width(), fitted.width()) << after;
        EXPECT_LE(window->height(), fitted.height()) << after;
    };
    // The setup panel is as wide as its widest row; the Python agent's file row must not be wider than the rest.
    const int panelWidth = window->setupPanel()->minimumSizeHint().width();
    // The Python agents exist where the build has Python (not in the sanitizer build); the banner part holds anyway.
    if (session->registry().agentPlugin(QStringLiteral("python"))) {
        SessionChoice python = session->choice();
        python.agentId = QStringLiteral("python");
        python.agentParameters = {
            {QLatin1String(scriptFileKey()),
             QStringLiteral(CRAWLERLAB_SOURCE_DIR "/templates/python-agent/q_learning_agent.py")}};
        ASSERT_TRUE(window->startWith(python));
        fitsTheProjector("a valid Python agent");
        EXPECT_LE(window->setupPanel()->minimumSizeHint().width(), panelWidth) << "the file row widens the panel";
        window->chooseScript(broken);
        ASSERT_FALSE(window->errorBanner()->message().isEmpty());
        fitsTheProjector("a Python agent with a syntax error");
    }
    window->errorBanner()->showError(QString(QStringLiteral("a message of many words that must wrap ")).repeated(20) +
                                     QStringLiteral("\n") + QString(QLatin1Char('x')).repeated(400) +
                                     QString(QStringLiteral("\n  a traceback line")).repeated(40));
    fitsTheProjector("a long message with a long traceback");
    window->errorBanner()->dismiss();
    fitsTheProjector("the banner dismissed");
}

// The learning curves open (Ctrl+L) under the table, and a refusal in the banner above it: the banner takes its
// lines from the table, not from the screen (the window grew 48 pixels past a projector and stayed so).
TEST_P(WindowFit, ABannerWithTheCurvesOpenNeverGrowsTheWindowBeyondAProjector) {
    const QSize fitted = kProjector - kFrame;
    window->resize(fitted);
    QTest::keyClick(window.get(), Qt::Key_L, Qt::ControlModifier);
    for (int i = 0; i < 3; ++i) QApplication::processEvents();
    ASSERT_TRUE(window->curvesDock()->isVisible());
    ASSERT_LE(window->minimumSizeHint().height(), fitted.height()) << "the curves alone do not fit";
    window->chooseEnvironment(QStringLiteral("serial-crawler"));
    ASSERT_FALSE(window->errorBanner()->message().isEmpty()) << "value iteration on the robot is refused";
    for (int i = 0; i < 3; ++i) QApplication::processEvents();
    EXPECT_LE(window->minimumSizeHint().height(), fitted.height());
    EXPECT_LE(window->height(), fitted.height());
}

INSTANTIATE_TEST_SUITE_P(Languages, WindowFit, ::testing::Values("en", "de"));

}  // namespace crawlerlab::gui::testing
