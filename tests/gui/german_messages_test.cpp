// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The messages that come from below the window (a plugin's refusal, the robot link, an experiment's values)
// reach a German window in German: typed and chosen as a teacher does, read where the teacher reads them.
#include <QSignalSpy>
#include <QStandardPaths>
#include <memory>

#include "app/charts/experiment_charts.h"
#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/window/error_banner.h"
#include "core/protocol/messages.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "robotlink/robot_monitor.h"
#include "sdk/translation.h"

namespace crawlerlab::gui::testing {

namespace {
class GermanMessagesTest : public ::testing::Test {
protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        ASSERT_EQ(installTranslations(QStringLiteral("de")), "de");
    }
    void TearDown() override {
        window.reset();
        session.reset();
        removeTranslations();
    }
    void openWindow() {
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        window = std::make_unique<MainWindow>(*session);
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
        window->resize(1280, 800);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    }
    QString banner() const { return window->errorBanner()->message(); }

    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};
}  // namespace

TEST_F(GermanMessagesTest, APluginsParameterErrorAndRefusalAreGerman) {
    openWindow();
    SetupPanel* setup = window->setupPanel();
    choose(setup->algorithmBox(), QStringLiteral("nnapprox"));
    ASSERT_EQ(session->choice().agentId, "nnapprox");
    typeInto(setup->agentEditor()->editorFor(QStringLiteral("hidden")), QStringLiteral("abc"));
    ASSERT_TRUE(waitFor([&] { return !banner().isEmpty(); }, 3000));
    EXPECT_TRUE(banner().contains(QString::fromUtf8("„abc“ ist keine Liste von bis zu 8 Schichtgrößen")))
        << banner().toStdString();
    // Named by the label beside the field, not by the command line's English key.
    EXPECT_TRUE(banner().contains(QString::fromUtf8("Verborgene Schichten: „abc“"))) << banner().toStdString();
    EXPECT_FALSE(banner().contains(QStringLiteral("'hidden'"))) << banner().toStdString();

    // The refusal of remote mode: the window's sentence and the plugin's reason, both German, no "((".
    choose(setup->environmentBox(), QStringLiteral("serial-crawler"));
    ASSERT_TRUE(waitFor([&] { return banner().contains(QString::fromUtf8("kann nicht")); }, 3000))
        << banner().toStdString();
    EXPECT_TRUE(banner().contains(QString::fromUtf8("die neuronale V-Funktion braucht ein Modell der Welt")))
        << banner().toStdString();
    EXPECT_FALSE(banner().contains(QStringLiteral("needs"))) << banner().toStdString();
    EXPECT_FALSE(banner().contains(QStringLiteral("))"))) << banner().toStdString();
}

TEST_F(GermanMessagesTest, TheRobotLinksErrorsAreGerman) {
    // What the link says in English (the CLI's log), the panel says in German.
    EXPECT_EQ(
        robot::RobotMonitor::describe(robot::LinkError(robot::LinkError::Kind::Nak, "the robot refused: OutOfRange",
                                                       static_cast<uint8_t>(robot::proto::ErrorCode::OutOfRange), 1)),
        QString::fromUtf8("der Roboter lehnte ab: ein Wert außerhalb seines Bereichs (OutOfRange)"));
    EXPECT_EQ(robot::RobotMonitor::describe(robot::LinkError(robot::LinkError::Kind::Disconnected,
                                                             "disconnected: no answer after 4 attempts",
                                                             robot::LinkError::NoAnswer, 4)),
              QString::fromUtf8("getrennt: keine Antwort nach 4 Versuchen"));
    // A port that is not there, as a teacher types one.
    robot::RobotMonitor monitor;
    QSignalSpy failed(&monitor, &robot::RobotMonitor::commandFailed);
    monitor.connectTo(QStringLiteral("/tmp/crawlerlab-no-such-port-%1").arg(QCoreApplication::applicationPid()), 57600);
    ASSERT_TRUE(failed.wait(5000));
    const QString message = failed.at(0).at(0).toString();
    EXPECT_TRUE(message.startsWith(QString::fromUtf8("Verbinden fehlgeschlagen: kann /tmp/crawlerlab-no-such-port")))
        << message.toStdString();
    EXPECT_FALSE(message.contains(QStringLiteral("cannot"))) << message.toStdString();
    // Qt's own reason (English where Qt has no translation for it) inside a German sentence.
    EXPECT_TRUE(message.contains(QString::fromUtf8("diesen Anschluss gibt es nicht ("))) << message.toStdString();
}

TEST_F(GermanMessagesTest, AnExperimentsSweptNumbersUseTheDecimalComma) {
    ExperimentSpec spec;
    spec.sweepKey = QStringLiteral("gamma");
    spec.sweepValues = {0.5, 0.99};
    EXPECT_EQ(charts::valueName(spec, 0), QString::fromUtf8("γ = 0,5"));
    EXPECT_EQ(charts::valueName(spec, 1), QString::fromUtf8("γ = 0,99"));
}

}  // namespace crawlerlab::gui::testing
