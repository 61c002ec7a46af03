// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window on a projector: its default layout fits 1024x768 with a window frame, in English and in German,
// and every combination of its docks fits 1280x800; at those sizes no label, button, combo box, spin box,
// title, tab or legend is cut. Measured on the real window: its minimum size as the window manager gets it
// (minimumSizeHint), then every visible widget's size against what its text needs.
#include <QApplication>
#include <QDockWidget>
#include <QStandardPaths>
#include <memory>

#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/run_commands.h"
#include "gui_test_support.h"
#include "layout_checks.h"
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

INSTANTIATE_TEST_SUITE_P(Languages, WindowFit, ::testing::Values("en", "de"));

}  // namespace crawlerlab::gui::testing
