// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A Python agent in the workbench, driven as a student drives it, with keys and clicks: choosing the "Python
// agent" algorithm asks for the file; its parameters appear in the editor; Reload picks up an edited file; an
// exception shows the traceback in the error banner and the window goes on. The banner's picture is saved
// (python-agent-banner.png in this test's build folder) for a person to look at.
#include <QClipboard>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QImage>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/script_chooser.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/world/world_document.h"
#include "gui_test_support.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui::testing {

namespace {

QString sourceFile(const char* path) {
    return QStringLiteral(CRAWLERLAB_SOURCE_DIR "/") + QLatin1String(path);
}

// When the file dialog opens, pastes `file` into its name field (Ctrl+V) and presses Enter, as a person would.
// Pasting, not typing: the offscreen platform gives the dialog no keyboard focus, and without it Qt's dialog
// leaves every folder typed on the way ("/", "/work", ...) selected, so Enter would open "/". A dialog that stays
// open is closed and reported, so that a failure never leaves the test waiting.
void answerTheFileDialogWith(const QString& file) {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, poll, [poll, file] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        poll->stop();
        poll->deleteLater();
        auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
        if (!name) {
            ADD_FAILURE() << "the file dialog has no name field";
            dialog->reject();
            return;
        }
        QApplication::clipboard()->setText(file);
        QTest::keyClick(name, Qt::Key_V, Qt::ControlModifier);
        QTest::keyClick(name, Qt::Key_Return);
        if (dialog->isVisible()) {
            ADD_FAILURE() << "the file dialog did not take " << file.toStdString();
            dialog->reject();
        }
    });
    poll->start(20);
}

void writeAgent(const QString& path, const QByteArray& values, const QByteArray& parameters) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("class Agent:\n    parameters = " + parameters +
               "\n"
               "    def __init__(self, info, **given): self.info = info\n"
               "    def act(self, s): return self.info.actions(s)[0]\n"
               "    def learn(self, *t): pass\n"
               "    def values(self): return [" +
               values +
               "] * self.info.states\n"
               "    def policy(self): return [[] for s in range(self.info.states)]\n");
}

class PythonAgentGui : public GuiTest {
protected:
    QComboBox* algorithmBox() { return window->setupPanel()->findChild<QComboBox*>(QStringLiteral("algorithmBox")); }
    ScriptChooser* chooser() { return window->setupPanel()->scriptChooser(); }
    QString chosenFile() const {
        return session->choice().agentParameters.value(QLatin1String(scriptFileKey())).toString();
    }
    // Selects the Python agent in the algorithm box with the arrow keys; the dialog that opens gets `file`.
    void choosePythonAgentWith(const QString& file) {
        QComboBox* box = algorithmBox();
        ASSERT_NE(box, nullptr);
        const int python = box->findData(QStringLiteral("python"));
        ASSERT_GE(python, 0);
        box->setFocus();
        answerTheFileDialogWith(file);
        while (box->currentIndex() != python)
            QTest::keyClick(box, box->currentIndex() > python ? Qt::Key_Up : Qt::Key_Down);
        processFor(50);
    }
    // Choose…, then the dialog.
    void chooseFile(const QString& file) {
        answerTheFileDialogWith(file);
        QTest::mouseClick(chooser()->chooseButton(), Qt::LeftButton);
        processFor(50);
    }
    // The run shortcuts need the window active again after the file dialog.
    void activate() {
        window->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    }
    // One N per step, each after the last has finished: Next is disabled while a step runs.
    void runSteps(int steps) {
        activate();
        for (int i = 0; i < steps; ++i) {
            QTest::keyClick(window.get(), Qt::Key_N);
            settle();
        }
    }
};

}  // namespace

TEST_F(PythonAgentGui, ChoosingThePythonAgentAsksForItsFileAndShowsItsParameters) {
    EXPECT_TRUE(chooser()->isHidden()) << "no file row for a compiled algorithm";
    const QString agent = sourceFile("templates/python-agent/q_learning_agent.py");
    choosePythonAgentWith(agent);
    EXPECT_EQ(session->choice().agentId, "python");
    EXPECT_EQ(chosenFile(), agent);
    EXPECT_FALSE(chooser()->isHidden());
    EXPECT_EQ(chooser()->findChild<QLineEdit*>(QStringLiteral("scriptFile"))->text(), "q_learning_agent.py");
    ParameterEditor* editor = window->setupPanel()->agentEditor();
    for (const char* key : {"alpha", "gamma", "epsilon", "time_limit"})
        EXPECT_NE(editor->editorFor(key), nullptr) << key;
    EXPECT_EQ(editor->editorFor("file"), nullptr) << "the file has its own row";
    runSteps(20);
    EXPECT_EQ(runner().snapshot().steps, 20);
    EXPECT_TRUE(runner().snapshot().failure.isEmpty());
}

TEST_F(PythonAgentGui, ReloadPicksUpTheEditedFileWithoutRestartingTheProgram) {
    const QTemporaryDir dir;
    const QString file = dir.filePath("student_agent.py");
    writeAgent(file, "1.0", "{'rate': 0.5}");
    choosePythonAgentWith(file);
    ASSERT_EQ(chosenFile(), file);
    runSteps(3);
    EXPECT_EQ(runner().snapshot().agent.values.at(0), 1.0f);
    EXPECT_EQ(window->setupPanel()->agentEditor()->editorFor("depth"), nullptr);
    // The student edits the file: another value, a new parameter.
    writeAgent(file, "2.0", "{'rate': 0.5, 'depth': 3}");
    QTest::mouseClick(chooser()->reloadButton(), Qt::LeftButton);
    processFor(50);
    EXPECT_NE(window->setupPanel()->agentEditor()->editorFor("depth"), nullptr);
    EXPECT_EQ(runner().snapshot().steps, 0) << "learning starts over";
    runSteps(3);
    EXPECT_EQ(runner().snapshot().agent.values.at(0), 2.0f);
}

TEST_F(PythonAgentGui, AnExceptionShowsTheTracebackInTheBannerAndTheWindowGoesOn) {
    choosePythonAgentWith(sourceFile("tests/python/agents/throwing_agent.py"));
    activate();
    settle();  // the window's layout with its docks as shown, before the banner has anything to say
    // The central widget (banner, setup and value table): the docks beside it may change which tab is in front.
    const int narrowest = window->centralWidget()->minimumSizeHint().width();
    QTest::keyClick(window.get(), Qt::Key_Space);  // Run
    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 20000));
    settle();
    ErrorBanner* banner = window->errorBanner();
    const QString first = banner->message().section('\n', 0, 0);
    EXPECT_EQ(
        first.toStdString(),
        "The run stopped: after step 4: throwing_agent.py, line 20, in update: ZeroDivisionError: division by zero");
    EXPECT_TRUE(banner->details().startsWith("Traceback (most recent call last):")) << banner->details().toStdString();
    EXPECT_TRUE(banner->details().contains("throwing_agent.py\", line 17, in learn"));
    auto* details = banner->findChild<QLabel*>(QStringLiteral("errorDetails"));
    ASSERT_NE(details, nullptr);
    EXPECT_TRUE(details->isVisible());
    EXPECT_EQ(window->statusBar()->currentMessage(), first) << "one line in the status bar";
    // On a classroom projector's 1024x768 the traceback's long lines wrap instead of widening the window (which
    // a screen that small then cuts, line numbers first).
    EXPECT_LE(window->centralWidget()->minimumSizeHint().width(), narrowest);
    EXPECT_LE(window->minimumSizeHint().width(), 1024 - 16) << "the window with its frame fits the projector";
    window->resize(1024, 768);
    settle();
    EXPECT_LE(details->heightForWidth(details->width()), details->height());
    EXPECT_LE(details->geometry().right(), banner->contentsRect().right());
    // The picture a person looks at: the banner with its traceback, above the value table.
    const QImage picture = window->grab().toImage();
    picture.save(QDir(QStringLiteral(CRAWLERLAB_BINARY_DIR "/tests/gui")).filePath("python-agent-banner.png"));
    const QPoint inside = banner->mapTo(window.get(), QPoint(4, banner->height() / 2));
    EXPECT_EQ(picture.pixelColor(inside * picture.devicePixelRatio()), QColor(0xfd, 0xe2, 0xe1));

    // Not fatal: the template, chosen next, learns in the same window, and the banner goes.
    chooseFile(sourceFile("templates/python-agent/q_learning_agent.py"));
    EXPECT_TRUE(banner->message().isEmpty());
    runSteps(30);
    EXPECT_EQ(runner().snapshot().steps, 30);
    EXPECT_TRUE(runner().snapshot().failure.isEmpty());
}

TEST_F(PythonAgentGui, AFileWithASyntaxErrorIsReportedAndTheRunningAgentStays) {
    const QString good = sourceFile("templates/python-agent/q_learning_agent.py");
    choosePythonAgentWith(good);
    const QTemporaryDir dir;
    const QString broken = dir.filePath("broken.py");
    QFile file(broken);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("class Agent:\n    def act(self, state)\n        return 0\n");
    file.close();
    chooseFile(broken);
    EXPECT_EQ(window->errorBanner()->message().section('\n', 0, 0).toStdString(),
              "broken.py, line 2: SyntaxError: expected ':' (q_learning_agent.py goes on learning)");
    EXPECT_EQ(chosenFile(), good) << "the previous agent goes on";
    runSteps(5);
    EXPECT_EQ(runner().snapshot().steps, 5);
}

// `crawlerlab --world preset:nosuch --algorithm py/nonexist.py` named only the world and quietly ran value iteration;
// `--algorithm py/nonexist.py` alone said 'Unknown algorithm'. Both are named, the file as a session names it.
TEST_F(PythonAgentGui, AMissingAgentFileAndABadWorldAreBothNamedAtTheStart) {
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("nonexist.py"));
    window.reset();
    MainWindow both(*session);
    EXPECT_FALSE(both.startDefault(QStringLiteral("preset:nosuch"), missing));
    const QString message = both.errorBanner()->message();
    EXPECT_TRUE(message.contains(missing + QStringLiteral(": cannot read it: No such file or directory")))
        << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("preset:nosuch"))) << message.toStdString();
    EXPECT_FALSE(message.contains(QStringLiteral("Unknown algorithm"))) << message.toStdString();
    // The classroom demo goes on, as after any bad start.
    EXPECT_EQ(session->choice().agentId, "valueiteration");
}

// An endless loop in act() (from its 6th call) holds the runner's thread until the plugin's time limit ends the
// call. Meanwhile the window says so, counts the 5 steps done, takes Pause for when the call returns and refuses
// Reset; at the end the run stays stopped at its 5 steps under the banner, not reset behind the user's back.
TEST_F(PythonAgentGui, AnAgentStuckInActIsNamedAndTheRunStaysWhereItStopped) {
    const QTemporaryDir dir;
    const QString file = dir.filePath("loop_agent.py");
    QFile script(file);
    ASSERT_TRUE(script.open(QIODevice::WriteOnly));
    script.write(
        "class Agent:\n"
        "    def __init__(self, info): self.info = info; self.n = 0\n"
        "    def act(self, s):\n"
        "        self.n += 1\n"
        "        while self.n > 5: pass\n"
        "        return self.info.actions(s)[0]\n"
        "    def learn(self, *t): pass\n"
        "    def values(self): return [0.0] * self.info.states\n"
        "    def policy(self): return [[] for s in range(self.info.states)]\n");
    script.close();
    choosePythonAgentWith(file);
    ASSERT_EQ(chosenFile(), file);
    // A time limit of 6 s instead of 10, typed as a student would; it applies to the agent built next (Reset). Room
    // for a loaded machine: the keys below must land while the call is still stuck.
    QWidget* limit = window->setupPanel()->agentEditor()->editorFor(QStringLiteral("time_limit"));
    ASSERT_NE(limit, nullptr);
    limit->setFocus();
    QTest::keyClick(limit, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(limit, "6");
    QTest::keyClick(limit, Qt::Key_Return);
    processFor(50);
    ASSERT_EQ(session->choice().agentParameters.value(QStringLiteral("time_limit")).toDouble(), 6.0);
    activate();
    QTest::keyClick(window.get(), Qt::Key_R);
    processFor(50);
    QTest::keyClick(window.get(), Qt::Key_F);
    const auto status = [this] { return window->statusBar()->currentMessage(); };
    ASSERT_TRUE(processUntil([&] { return status().contains("act()"); }, 2500)) << status().toStdString();
    // The seconds as the watch saw them first (1 s, or more when this machine is loaded), then counting on.
    const QRegularExpression note(
        QStringLiteral("^The agent python has not returned from act\\(\\) for (\\d+) s \\(its time limit: 6 s\\); the "
                       "run goes on when "
                       "it returns$"));
    const QRegularExpressionMatch first = note.match(status());
    ASSERT_TRUE(first.hasMatch()) << status().toStdString();
    EXPECT_EQ(window->runControls()->stepText().toStdString(), "Step 5") << "the steps done before the call";
    const int seconds = first.captured(1).toInt();
    ASSERT_TRUE(processUntil(
        [&] {
            const QRegularExpressionMatch later = note.match(status());
            return later.hasMatch() && later.captured(1).toInt() > seconds;
        },
        2500))
        << "it counts: " << status().toStdString();

    QTest::keyClick(window.get(), Qt::Key_P);
    EXPECT_TRUE(status().endsWith("; the run pauses when it returns")) << status().toStdString();
    EXPECT_TRUE(window->runControls()->showsRunning()) << "not paused yet, and the buttons say so";
    QTest::keyClick(window.get(), Qt::Key_R);
    EXPECT_TRUE(status().endsWith("; Reset and a new run are refused until it returns")) << status().toStdString();
    // A structural edit (the slip) would start learning over, which waits for the call: it is taken back at once
    // and the window goes on (it waited out the time limit, frozen, and then applied the edit).
    window->worldDocument()->setSlip(0.1);
    processFor(100);
    EXPECT_EQ(window->worldDocument()->world().slip, 0) << "the edit is taken back";
    EXPECT_TRUE(window->errorBanner()->message().isEmpty()) << "the call is still stuck: the window did not wait";
    EXPECT_TRUE(status().endsWith("; Reset and a new run are refused until it returns")) << status().toStdString();

    ASSERT_TRUE(processUntil([this] { return !window->errorBanner()->message().isEmpty(); }, 7000));
    settle();
    processFor(100);
    const QString banner = window->errorBanner()->message().section('\n', 0, 0);
    EXPECT_TRUE(banner.startsWith("The run stopped: ")) << banner.toStdString();
    EXPECT_TRUE(banner.contains("act")) << banner.toStdString();
    EXPECT_EQ(runner().snapshot().steps, 5) << "kept, not reset";
    EXPECT_EQ(window->runControls()->stepText().toStdString(), "Step 5");
    EXPECT_FALSE(window->runControls()->showsRunning());
    EXPECT_FALSE(status().contains("has not returned")) << status().toStdString();
    window->grab().save(QDir(QStringLiteral(CRAWLERLAB_BINARY_DIR "/tests/gui")).filePath("python-agent-stuck.png"));
}

// A call that is only slow (4 s in the 3rd act()) is named while it lasts; Pause pressed then is done when it
// returns, and the note gives way to "Paused" rather than staying behind.
TEST_F(PythonAgentGui, ASlowCallIsNamedWhileItLastsAndPauseIsDoneWhenItReturns) {
    const QTemporaryDir dir;
    const QString file = dir.filePath("slow_agent.py");
    QFile script(file);
    ASSERT_TRUE(script.open(QIODevice::WriteOnly));
    script.write(
        "import time\n"
        "class Agent:\n"
        "    def __init__(self, info): self.info = info; self.n = 0\n"
        "    def act(self, s):\n"
        "        self.n += 1\n"
        "        if self.n == 3: time.sleep(4)\n"
        "        return self.info.actions(s)[0]\n"
        "    def learn(self, *t): pass\n"
        "    def values(self): return [0.0] * self.info.states\n"
        "    def policy(self): return [[] for s in range(self.info.states)]\n");
    script.close();
    choosePythonAgentWith(file);
    ASSERT_EQ(chosenFile(), file);
    activate();
    QTest::keyClick(window.get(), Qt::Key_F);
    const auto status = [this] { return window->statusBar()->currentMessage(); };
    ASSERT_TRUE(processUntil([&] { return status().contains("act()"); }, 2500)) << status().toStdString();
    EXPECT_EQ(window->runControls()->stepText().toStdString(), "Step 2");
    QTest::keyClick(window.get(), Qt::Key_P);
    EXPECT_TRUE(status().endsWith("; the run pauses when it returns")) << status().toStdString();
    settle();
    processFor(100);
    EXPECT_EQ(status().toStdString(), "Paused");
    EXPECT_EQ(runner().snapshot().steps, 3) << "the slow step, then the pause";
    EXPECT_TRUE(window->errorBanner()->message().isEmpty());
    EXPECT_FALSE(window->runControls()->showsRunning());
}

}  // namespace crawlerlab::gui::testing
