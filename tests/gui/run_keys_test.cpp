// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The run keys after a parameter field: a field keeps the keys typed into it, and Escape, a click on the value
// table or a click on a run button gives them back to the run (Space, N, F, P). Real key and mouse events, each
// to the widget that has the focus, as a keyboard sends them.
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QStatusBar>
#include <QTest>
#include <QToolButton>
#include <chrono>
#include <thread>

#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
// The line edit of the setup panel's γ box, where a teacher clicks to type a discount.
QLineEdit* gammaField(MainWindow& window) {
    for (QAbstractSpinBox* box : window.setupPanel()->findChildren<QAbstractSpinBox*>())
        if (box->objectName() == QLatin1String("gamma")) return box->findChild<QLineEdit*>();
    return nullptr;
}

void press(Qt::Key key) {
    QTest::keyClick(QApplication::focusWidget(), key);
}
}  // namespace

TEST_F(GuiTest, TheRunKeysComeBackAfterAFieldByEscapeOrAClickOnTheTableOrOnARunButton) {
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QLineEdit* gamma = gammaField(*window);
    ASSERT_NE(gamma, nullptr);

    QTest::mouseClick(gamma, Qt::LeftButton);
    ASSERT_TRUE(gamma->hasFocus());
    press(Qt::Key_Space);
    EXPECT_FALSE(runner().isLearning()) << "a key typed into a field is the field's";
    press(Qt::Key_Escape);
    EXPECT_FALSE(gamma->hasFocus()) << "Escape leaves the field";
    press(Qt::Key_Space);
    EXPECT_TRUE(runner().isLearning()) << "Space runs after Escape";
    press(Qt::Key_P);
    settle();
    EXPECT_FALSE(runner().isLearning());

    QTest::mouseClick(gamma, Qt::LeftButton);
    ASSERT_TRUE(gamma->hasFocus());
    QTest::mouseClick(window->valueTable(), Qt::LeftButton);
    EXPECT_FALSE(gamma->hasFocus()) << "a click on the table takes the focus from the field";
    const long long before = runner().snapshot().steps;
    press(Qt::Key_N);
    settle();
    EXPECT_EQ(runner().snapshot().steps, before + 1) << "N steps after a click on the table";

    QTest::mouseClick(gamma, Qt::LeftButton);
    ASSERT_TRUE(gamma->hasFocus());
    QToolButton* runButton = nullptr;
    for (QToolButton* button : window->findChildren<QToolButton*>())
        if (button->defaultAction() == window->runControls()->runAction()) runButton = button;
    ASSERT_NE(runButton, nullptr);
    QTest::mouseClick(runButton, Qt::LeftButton);
    EXPECT_TRUE(runner().isLearning());
    press(Qt::Key_Space);
    EXPECT_FALSE(runner().isLearning()) << "Space pauses a run started by a click while a field had the focus";
    settle();
    EXPECT_DOUBLE_EQ(session->choice().agentParameters.value("gamma").toDouble(), 0.95) << "γ as it was";
}

// The kind or the algorithm that learns, chosen again in its box during a run (F4, Enter: the box reports the
// same item): nothing changes and nothing is asked (it offered to discard the run).
TEST_F(GuiTest, ChoosingTheKindOrAlgorithmThatLearnsAgainAsksNothingAndKeepsTheRun) {
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_Space);
    ASSERT_TRUE(runner().isLearning());
    for (QComboBox* box : {window->setupPanel()->environmentBox(), window->setupPanel()->algorithmBox()}) {
        const QString before = box->currentText();
        QTest::mouseClick(box, Qt::LeftButton);  // opens its list
        ASSERT_TRUE(processUntil([&] { return box->view()->isVisible(); }, 5000));
        QTest::keyClick(box->view(), Qt::Key_Return);  // the item it shows
        processFor(100);
        EXPECT_EQ(QApplication::activeModalWidget(), nullptr) << "asked about " << before.toStdString();
        EXPECT_EQ(box->currentText(), before);
        EXPECT_TRUE(runner().isLearning()) << "the run goes on after " << before.toStdString();
    }
    runner().pause();
    settle();
}

// N pressed again while the last N's step is still computed (xdotool's 12 ms apart, a slow agent) is one more
// step, not a key dropped with "learning runs; Pause (P) first" when nothing ran on. The runner is held busy by a
// task of 300 ms, so every press falls on a step still to be done, and a frame is drawn between the presses.
TEST_F(GuiTest, QuickNPressesDuringAStepAreAllSteps) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    const long long before = runner().snapshot().steps;
    runner().post([](Stepper&) { std::this_thread::sleep_for(std::chrono::milliseconds(300)); });
    for (int press = 0; press < 3; ++press) {
        QTest::keyClick(window.get(), Qt::Key_N);
        window->refreshNow();
        EXPECT_TRUE(window->runControls()->nextAction()->isEnabled()) << "press " << press;
    }
    EXPECT_FALSE(window->statusBar()->currentMessage().contains(QStringLiteral("Pause (P) first")))
        << window->statusBar()->currentMessage().toStdString();
    settle();
    EXPECT_EQ(runner().snapshot().steps, before + 3);
}

}  // namespace crawlerlab::gui::testing
