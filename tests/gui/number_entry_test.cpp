// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A parameter typed as a class types it: in German "0,5" and "0.5" are both γ = 0.5 (a dropped comma once gave
// γ = 0), and the mouse wheel over a box that was not clicked scrolls the panel instead of changing γ.
#include <QAbstractSpinBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpontaneKeyEvent>
#include <QStatusBar>
#include <QTest>
#include <QWheelEvent>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "gui_test_support.h"
#include "sdk/translation.h"

namespace crawlerlab::gui {
namespace {
using testing::inTreePluginDir;
using testing::processFor;

QDoubleSpinBox* gammaBox(MainWindow& window) {
    return qobject_cast<QDoubleSpinBox*>(window.setupPanel()->agentEditor()->editorFor("gamma"));
}

void typeInto(QDoubleSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

class GermanNumberEntry : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_EQ(installTranslations(QStringLiteral("de")), "de");
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        window = std::make_unique<MainWindow>(*session);
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
        window->resize(1024, 768);
        window->show();
        window->activateWindow();
        processFor(50);
    }
    void TearDown() override {
        window.reset();
        session.reset();
        removeTranslations();
    }
    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};

TEST_F(GermanNumberEntry, CommaAndPointAreBothTheDecimalMark) {
    QDoubleSpinBox* box = gammaBox(*window);
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->text(), "0,950") << "German shows its decimal comma";
    typeInto(box, "0,5");
    EXPECT_DOUBLE_EQ(box->value(), 0.5);
    EXPECT_EQ(window->statusBar()->currentMessage(), "Diskontfaktor γ = 0,5: gilt ab dem nächsten Schritt")
        << "the setting as the panel names it, in German numbers (it said \"gamma = 0.5\")";
    typeInto(box, "0.25");
    EXPECT_DOUBLE_EQ(box->value(), 0.25);
    processFor(50);
    EXPECT_DOUBLE_EQ(session->choice().agentParameters.value("gamma").toDouble(), 0.25)
        << "the run learns with what was typed";
}

// Scientific notation is the number it says or refused (Enter brings the value before back); it used to drop
// the "e" and what followed, and to apply each keystroke on the way, so "1e-3" became ε = 1 and "1e999" γ = 1.
TEST_F(GermanNumberEntry, ScientificNotationIsTheNumberItSaysOrRefused) {
    auto* epsilon = qobject_cast<QDoubleSpinBox*>(window->setupPanel()->agentEditor()->editorFor("epsilon"));
    ASSERT_NE(epsilon, nullptr);
    typeInto(epsilon, "1e-3");
    EXPECT_DOUBLE_EQ(epsilon->value(), 0.001);
    typeInto(epsilon, "2,5E-1");
    EXPECT_DOUBLE_EQ(epsilon->value(), 0.25);
    typeInto(epsilon, "1e999");
    EXPECT_DOUBLE_EQ(epsilon->value(), 0.25) << "out of range: refused, the value before back";
    typeInto(epsilon, "1e-7");
    EXPECT_DOUBLE_EQ(epsilon->value(), 0.25) << "finer than the box holds: refused, never rounded to 0";
    typeInto(epsilon, "5");
    EXPECT_DOUBLE_EQ(epsilon->value(), 0.25) << "5 alone is out of range";
    processFor(50);
    EXPECT_DOUBLE_EQ(session->choice().agentParameters.value("epsilon").toDouble(), 0.25);
    QDoubleSpinBox* gamma = gammaBox(*window);
    typeInto(gamma, "1e999");
    EXPECT_DOUBLE_EQ(gamma->value(), 0.95);
    typeInto(gamma, "9.5e-1");
    EXPECT_DOUBLE_EQ(gamma->value(), 0.95);
    processFor(50);
    EXPECT_DOUBLE_EQ(session->choice().agentParameters.value("gamma").toDouble(), 0.95) << "γ never passed 1";
}

// A typed value that is not taken (a letter, a sign the range has not, a number beyond it) says why, naming the
// range, and the box turns red; it was dropped without a word.
TEST_F(GermanNumberEntry, ARefusedValueNamesTheRangeAndFramesTheBox) {
    QDoubleSpinBox* gamma = gammaBox(*window);
    ASSERT_NE(gamma, nullptr);
    typeInto(gamma, "1,5");
    processFor(20);
    EXPECT_DOUBLE_EQ(gamma->value(), 0.95);
    EXPECT_EQ(window->statusBar()->currentMessage().toStdString(),
              "Diskontfaktor γ erlaubt Zahlen von 0 bis 1: „1,5“ gehört nicht dazu, es bleibt bei 0,95");
    EXPECT_EQ(gamma->palette().color(QPalette::Base), QColor(0xfd, 0xe2, 0xe1)) << "the box turns red";
    QTest::keyClick(gamma, Qt::Key_Backspace);
    EXPECT_NE(gamma->palette().color(QPalette::Base), QColor(0xfd, 0xe2, 0xe1)) << "not after the next edit";
    auto* epsilon = qobject_cast<QDoubleSpinBox*>(window->setupPanel()->agentEditor()->editorFor("epsilon"));
    ASSERT_NE(epsilon, nullptr);
    typeInto(epsilon, "abc");
    processFor(20);
    EXPECT_TRUE(window->statusBar()->currentMessage().contains("erlaubt Zahlen von 0 bis 1: „c“"))
        << window->statusBar()->currentMessage().toStdString();
    window->statusBar()->clearMessage();
    // An arrow key's step stays within the range by itself: no note.
    epsilon->setFocus();
    QTest::keyClick(epsilon, Qt::Key_Up);
    processFor(20);
    EXPECT_TRUE(window->statusBar()->currentMessage().isEmpty() ||
                !window->statusBar()->currentMessage().contains("erlaubt"))
        << window->statusBar()->currentMessage().toStdString();
}

TEST_F(GermanNumberEntry, TheWheelChangesOnlyABoxThatWasClicked) {
    QDoubleSpinBox* box = gammaBox(*window);
    ASSERT_NE(box, nullptr);
    window->valueTable()->setFocus();
    processFor(20);
    const double before = box->value();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    // Spontaneous, as the platform's: QApplication then first gives the focus to a widget that takes it by the
    // wheel (in an active window, as on a desktop), and the box has it by the time it sees the turn.
    const auto turn = [&] {
        const QPointF at(box->width() / 2.0, box->height() / 2.0);
        QWheelEvent wheel(at, box->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QSpontaneKeyEvent::setSpontaneous(&wheel);
        qApp->notify(box, &wheel);  // sendEvent() would clear the spontaneous mark
    };
    turn();
    EXPECT_DOUBLE_EQ(box->value(), before) << "a wheel turn in passing changed γ";
    EXPECT_FALSE(box->hasFocus()) << "a wheel turn in passing took the focus (and the next turn changes γ)";
    turn();
    EXPECT_DOUBLE_EQ(box->value(), before) << "a second wheel turn in passing changed γ";
    QTest::mouseClick(box->findChild<QLineEdit*>(), Qt::LeftButton);
    ASSERT_TRUE(box->hasFocus());
    turn();
    EXPECT_LT(box->value(), before) << "a clicked box takes the wheel";
}

}  // namespace
}  // namespace crawlerlab::gui
