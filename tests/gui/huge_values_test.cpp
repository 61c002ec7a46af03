// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Numbers a student may legally give (a learning rate of 5, rewards up to the float range's 3.4e38) make the
// values diverge or overflow: the run stops with the CLI's words, and no view or chart crashes or loops on the
// infinite or huge values it is left with.
#include <QDir>
#include <QFile>
#include <QLogValueAxis>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <limits>

#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/window/error_banner.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
// Every axis of every chart of the curves dock has a finite range.
void expectFiniteAxes(const LearningCurvesPanel& curves) {
    for (int c = 0; c < LearningCurvesPanel::ChartCount; ++c) {
        for (QAbstractAxis* axis : curves.chart(static_cast<LearningCurvesPanel::Chart>(c))->axes()) {
            if (auto* log = qobject_cast<QLogValueAxis*>(axis)) {
                EXPECT_TRUE(std::isfinite(log->min()) && std::isfinite(log->max()) && log->min() > 0)
                    << "chart " << c << ": " << log->min() << " to " << log->max();
            }
        }
    }
}

class HugeValuesTest : public GuiTest {
protected:
    QString banner() const { return window->errorBanner()->message(); }
    void pressUntilStopped(int presses) {
        window->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
        for (int i = 0; i < presses && banner().isEmpty(); ++i) {
            QTest::keyClick(window.get(), Qt::Key_N);  // Next iteration
            settle();
        }
        ASSERT_TRUE(processUntil([this] { return !banner().isEmpty(); }, 5000));
        settle();
        processFor(300);  // the curves' redraw, the frames of the table and the robot dock
    }
    // A 2x2 world file whose every reward is `reward`, written into the test's folder.
    QString worldOf(double reward) {
        const QString path = folder.filePath(QStringLiteral("huge.world.json"));
        QFile file(path);
        EXPECT_TRUE(file.open(QIODevice::WriteOnly));
        const QByteArray r = QByteArray::number(reward, 'g', 9);
        file.write(
            "{\"format\": \"crawlerlab.world\", \"version\": 1, \"rows\": 2, \"cols\": 2, \"rewards\": "
            "{\"right\": [[" +
            r + ", " + r + "], [" + r + ", " + r + "]], \"left\": [[" + r + ", " + r + "], [" + r + ", " + r + "]]}}");
        return path;
    }
    QTemporaryDir folder;
};
}  // namespace

// The guide's demonstration of a learning rate too large: backprop at η 5 diverges at the first iteration.
TEST_F(HugeValuesTest, NnapproxDivergingAtLearningRateFiveStopsTheRunWithTheCliWords) {
    SessionChoice choice = session->choice();
    choice.agentId = QStringLiteral("nnapprox");
    choice.agentParameters = {{QStringLiteral("trainer"), QStringLiteral("backprop")},
                              {QStringLiteral("learning_rate"), 5.0}};
    ASSERT_TRUE(window->startWith(choice));
    pressUntilStopped(3);
    EXPECT_TRUE(banner().contains(QStringLiteral("are no longer finite (NaN or infinity)"))) << banner().toStdString();
    expectFiniteAxes(*window->findChild<LearningCurvesPanel*>());
    EXPECT_TRUE(window->isVisible());
}

// Rewards at the format's limit: the second sweep leaves the float range; the planner says so. On the
// reward-table crawler (the window's first kind) the greedy choice over r + γV, all infinite, came first and
// was reported as "chose no action in state 1, which has actions".
TEST_F(HugeValuesTest, RewardsAtTheFloatLimitStopThePlannerWithItsMessage) {
    ASSERT_TRUE(folder.isValid());
    for (const QString& kind : {QStringLiteral("gridworld"), QStringLiteral("crawler-table")}) {
        ASSERT_TRUE(window->chooseEnvironment(kind));
        ASSERT_TRUE(window->openWorld(worldOf(3.4e38)));
        window->errorBanner()->dismiss();
        pressUntilStopped(4);
        EXPECT_TRUE(banner().contains(QStringLiteral("left the float range (±3.4e38): scale the rewards down")))
            << kind.toStdString() << ": " << banner().toStdString();
        expectFiniteAxes(*window->findChild<LearningCurvesPanel*>());
    }
}

// 1e38 does not overflow at once: V grows to 1e38 / (1 - γ) over the sweeps, past the float range.
TEST_F(HugeValuesTest, RewardsOfTenToTheThirtyEightRunUntilThePlannerStops) {
    ASSERT_TRUE(folder.isValid());
    ASSERT_TRUE(window->openWorld(worldOf(1e38)));
    pressUntilStopped(40);
    EXPECT_TRUE(banner().contains(QStringLiteral("left the float range"))) << banner().toStdString();
    expectFiniteAxes(*window->findChild<LearningCurvesPanel*>());
}

}  // namespace crawlerlab::gui::testing
