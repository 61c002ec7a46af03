// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The lesson, played on the real window of an X server with a window manager (tests/gui/on_x_display.sh) at
// 1024x768, with clicks and keys as a teacher gives them, once in English and once in German: the first start,
// flat, Next iteration three times, a run with a delay, full speed from it, pause (the curves from step 0),
// γ 0.5 and 0.99, ε 0 and 1, the flat table made rough in the editor, undo and redo, save and reopen,
// Q-learning, the neural V-function, the exports of the table and a chart (the robot's stages are still to
// come). At every stage the window's frame is on the screen and a screenshot is written to
// $CRAWLERLAB_LESSON_SHOTS (a temporary folder without it); with CRAWLERLAB_DOC_IMAGES=DIR the user guide's
// pictures are written there too.
#include <QChart>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLineSeries>
#include <QMessageBox>
#include <QScreen>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <cmath>
#include <memory>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/robot/robot_view.h"
#include "app/gui/robot/virtual_robot.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/main_window.h"
#include "app/gui/world/world_chooser.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "app/gui/world/world_grid_editor.h"
#include "gui_test_support.h"
#include "layout_checks.h"
#include "lesson_driver.h"
#include "sdk/translation.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
// The projector the lesson is given on (the test's offscreen screen, tests/gui/projector-screen.json), less a
// window frame's title bar and borders.
const QSize kProjector(1024, 768);
const QSize kFrame(8, 40);

const char* const kRun = "crawlerlab::gui::RunControls";
const char* const kPanel = "crawlerlab::gui::RobotPanel";
const char* const kWindow = "crawlerlab::gui::MainWindow";

class Lesson : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        language = QString::fromLatin1(GetParam());
        ASSERT_EQ(installTranslations(language), language);
        const QString given = qEnvironmentVariable("CRAWLERLAB_LESSON_SHOTS");
        shots = given.isEmpty() ? scratch.path() : given;
        ASSERT_TRUE(QDir().mkpath(shots));
        docImages = qEnvironmentVariable("CRAWLERLAB_DOC_IMAGES");
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        window = std::make_unique<MainWindow>(*session);
        // As crawlerlab starts: the classroom demo, at its default size on this screen.
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
        window->resize(window->defaultSize());
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        window->activateWindow();
        // The window manager frames and places the window a moment after it is shown.
        waitFor([&] { return window->screen()->geometry().contains(window->frameGeometry()); }, 2000);
    }
    void TearDown() override {
        window.reset();
        session.reset();
        removeTranslations();
    }

    /** A screenshot of `widget` as stage `stage` (and, in English, as the guide's `docName` when given). */
    void shoot(const QString& stage, QWidget* widget = nullptr, const QString& docName = {}) {
        QApplication::processEvents();
        window->refreshNow();
        QApplication::processEvents();
        // On the projector at every stage, frame included: nothing the lesson did widened the window past it.
        EXPECT_TRUE(window->screen()->geometry().contains(window->frameGeometry()))
            << stage.toStdString() << ": the window's frame " << window->frameGeometry().width() << "x"
            << window->frameGeometry().height() << " at " << window->frameGeometry().x() << ","
            << window->frameGeometry().y();
        const QPixmap picture = (widget ? widget : window.get())->grab();
        ASSERT_TRUE(picture.save(QDir(shots).filePath(
            QStringLiteral("%1-%2-%3.png").arg(language).arg(++stageNumber, 2, 10, QLatin1Char('0')).arg(stage))));
        if (!docImages.isEmpty() && !docName.isEmpty() &&
            (language == QLatin1String("en") || docName.endsWith("-de.png"))) {
            ASSERT_TRUE(picture.save(QDir(docImages).filePath(docName)));
        }
    }
    void key(Qt::Key k, Qt::KeyboardModifiers modifiers = {}) {
        // The window manager gives the window its focus back a moment after a dialog closed; until it has, the
        // window's shortcuts are not its to take (a person's key would go to the closing dialog, or nowhere).
        if (!QApplication::activeModalWidget()) {
            EXPECT_TRUE(QTest::qWaitForWindowActive(window.get(), 3000));
        }
        // Where the focus is, as a key press lands: the shortcuts are the window's.
        QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : window.get();
        QTest::keyClick(target, k, modifiers);
    }
    /** Types `text` key by key where the focus is, as it moves: the first key of a number opens the editor. */
    void typeKeys(const QString& text) {
        for (const QChar c : text) QTest::keyClick(QApplication::focusWidget(), c.toLatin1());
    }
    /** A click on Next iteration, and the teacher's look at the step it made before the next click. */
    void nextIteration() {
        const long long before = steps();
        // The button is off while a step is under way, as the run controls show it.
        ASSERT_TRUE(waitFor(
            [&] {
                const QAbstractButton* next = buttonNamed(*window, shown(kRun, "&Next iteration"));
                return next && next->isEnabled() && !session->runner().isRunning();
            },
            5000));
        click(*window, shown(kRun, "&Next iteration"));
        ASSERT_TRUE(waitFor([&] { return steps() == before + 1; }, 5000)) << "Next iteration made no step";
    }
    long long steps() { return session->runner().snapshot().steps; }
    void waitIdle() {
        ASSERT_TRUE(waitFor([&] { return !session->runner().isRunning(); }, 20000));
        window->refreshNow();
    }
    QDoubleSpinBox* parameterBox(const char* key) {
        return qobject_cast<QDoubleSpinBox*>(window->setupPanel()->agentEditor()->editorFor(QLatin1String(key)));
    }
    RobotPanel& panel() { return *window->robotPanel(); }

    QString language;
    QTemporaryDir scratch;
    QString shots;
    QString docImages;
    int stageNumber = 0;
    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};
}  // namespace

TEST_P(Lesson, TheTeachersPathWorksWithRealKeysAndClicks) {
    QElapsedTimer lessonClock;
    lessonClock.start();
    ASSERT_EQ(window->screen()->geometry().size(), kProjector) << "the test's screen is the projector's";
    ASSERT_LE((window->frameGeometry().size()).width(), kProjector.width());
    EXPECT_LE(window->height() + kFrame.height(), kProjector.height());

    // First start: the paper's reward-table crawler on flat, drawn in the robot view, nothing cut.
    EXPECT_EQ(window->setupPanel()->environmentBox()->currentData().toString(), "crawler-table");
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), "preset:flat");
    EXPECT_TRUE(window->robotView()->hasAnimation()) << "the paper's crawler is drawn";
    const QStringList cut = clippedWidgets(*window);
    EXPECT_TRUE(cut.isEmpty()) << cut.join('\n').toStdString();
    shoot("start", nullptr, language == "de" ? "main-window-de.png" : "main-window-start.png");

    // flat: chosen in the World box (it is already; the box says so and nothing restarts).
    choose(window->setupPanel()->worldChooser(), QStringLiteral("preset:flat"));
    EXPECT_EQ(session->choice().environmentParameters.value("table").toString(), "preset:flat");

    // Next iteration three times: three steps, the counter says so, the crawler moved.
    for (int i = 0; i < 3; ++i) nextIteration();
    ASSERT_EQ(steps(), 3);
    window->refreshNow();
    EXPECT_EQ(window->runControls()->stepText(), shown(kRun, "Step %1").arg(3));
    shoot("next-iteration", window->valueTable(), "value-table-early.png");

    // Run with the slider's delay, then Full speed from the running run, without a pause in between.
    window->curvesDock()->toggleViewAction()->trigger();  // View → Learning curves (Ctrl+L)
    ASSERT_TRUE(window->curvesDock()->isVisible());
    click(*window, shown(kRun, "&Run"));
    ASSERT_TRUE(waitFor([&] { return steps() >= 6; }, 10000));
    EXPECT_TRUE(session->runner().isRunning());
    shoot("run-with-delay", window->robotDock(), "robot-view.png");
    // The World box has the focus now, as after a click on it: F must not reach it.
    window->setupPanel()->worldChooser()->setFocus();
    key(Qt::Key_F);
    ASSERT_TRUE(waitFor([&] { return steps() > 100000; }, 30000)) << "full speed from a delayed run";
    key(Qt::Key_F);  // again: full speed is on already, and the key goes nowhere else
    QApplication::processEvents();
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), "preset:flat");
    EXPECT_EQ(session->choice().environmentParameters.value("table").toString(), "preset:flat");
    EXPECT_TRUE(session->runner().isRunning());
    ASSERT_TRUE(waitFor(
        [&] {
            return window->valueTable()->hasCycle() &&
                   std::fabs(window->valueTable()->cycle().cycle.averageReward - 0.4) < 1e-6;
        },
        30000))
        << window->valueTable()->caption().toStdString();
    // The number a class reads off, with the language's decimal point.
    EXPECT_TRUE(window->valueTable()->caption().contains(language == "de" ? "0,400" : "0.400"))
        << window->valueTable()->caption().toStdString();
    shoot("full-speed");

    // Pause: the curves cover the run from step 1, the rise from 0 to 0.4 included.
    key(Qt::Key_P);
    waitIdle();
    LearningCurvesPanel& curves = *window->curves();
    ASSERT_TRUE(waitFor([&] { return curves.stepsSeen() == steps(); }, 5000));
    auto* reward = qobject_cast<QLineSeries*>(curves.chart(LearningCurvesPanel::Reward)->series().front());
    ASSERT_TRUE(reward && reward->count() > 10);
    EXPECT_LE(reward->at(0).x(), steps() / 200.0);
    double low = 1, high = 0;
    for (const QPointF& p : reward->points()) low = std::min(low, p.y()), high = std::max(high, p.y());
    EXPECT_LE(low, 0.05);
    // The envelope of a 50-step average: exploration's lucky moves lift a window a little above the gait's 0.4.
    EXPECT_GE(high, 0.37);
    EXPECT_LE(high, 0.5);
    shoot("pause", nullptr, language == "en" ? "main-window.png" : QString());
    shoot("curves", window->curvesDock());
    shoot("value-table", window->valueTable(), "value-table.png");
    window->curvesDock()->toggleViewAction()->trigger();

    // γ 0.5 and 0.99, ε 0 and 1, typed into their boxes; each applies from the next step, as the next
    // iterations show.
    const struct {
        const char* key;
        const char* value;
        double expected;
    } settings[] = {{"gamma", "0.5", 0.5}, {"gamma", "0.99", 0.99}, {"epsilon", "0", 0}, {"epsilon", "1", 1}};
    for (const auto& setting : settings) {
        QDoubleSpinBox* box = parameterBox(setting.key);
        ASSERT_TRUE(box && box->isVisible()) << setting.key;
        typeInto(box, QLocale().toString(setting.expected));
        EXPECT_DOUBLE_EQ(session->choice().agentParameters.value(setting.key).toDouble(), setting.expected);
        const long long before = steps();
        for (int i = 0; i < 5; ++i) nextIteration();
        ASSERT_EQ(steps(), before + 5);
        shoot(QStringLiteral("%1-%2").arg(setting.key, setting.value), window->valueTable());
    }
    EXPECT_NEAR(session->runner().snapshot().agent.epsilon, 1.0, 1e-6);
    // The classroom's values again before the next part of the lesson.
    typeInto(parameterBox("gamma"), QLocale().toString(0.95));
    typeInto(parameterBox("epsilon"), QLocale().toString(0.1));

    // Make rough in the editor: the lowest row pays double (the paper's Figure 10), typed into its triangles.
    WorldGridEditor& grid = *window->worldEditor()->grid();
    QString error;
    const std::optional<World> rough = loadWorld(QStringLiteral("preset:rough"), &error);
    ASSERT_TRUE(rough);
    int edits = 0;
    for (int col = 0; col < 5; ++col) {
        for (int action : {int(core::Left), int(core::Right)}) {
            const core::Value wanted = rough->reward(4, col, action);
            if (window->worldDocument()->world().reward(4, col, action) == wanted) continue;
            QTest::mouseClick(&grid, Qt::LeftButton, {}, grid.slotCentre(4, col, action).toPoint());
            typeKeys(QString::number(wanted));
            ASSERT_TRUE(grid.isEditing());
            QTest::keyClick(grid.inPlaceEditor(), Qt::Key_Return);
            ++edits;
        }
    }
    EXPECT_EQ(edits, 8);
    EXPECT_EQ(window->worldDocument()->world().rewards, rough->rewards);
    EXPECT_EQ(session->model()->rewards, rough->rewards) << "the edits reach the running world";
    const QString editedFlat = QCoreApplication::translate("crawlerlab::gui::WorldChooser", "%1 (edited)").arg("flat");
    EXPECT_NE(editedFlat, "flat");
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentText(), editedFlat)
        << "the World box does not say that flat learns no more";
    typeInto(window->worldEditor()->nameEdit(), QStringLiteral("Rough, edited in class"));
    EXPECT_EQ(window->worldDocument()->world().name, "Rough, edited in class");
    EXPECT_TRUE(window->windowTitle().startsWith("Rough, edited in class")) << window->windowTitle().toStdString();
    shoot("rough-in-the-editor", window->editorDock(), "reward-editor.png");

    // Undo and redo: the name, then the last reward, and back.
    grid.setFocus();
    key(Qt::Key_Z, Qt::ControlModifier);
    key(Qt::Key_Z, Qt::ControlModifier);
    EXPECT_NE(window->worldDocument()->world().rewards, rough->rewards);
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(window->worldDocument()->world().rewards, rough->rewards);
    EXPECT_EQ(window->worldDocument()->world().name, "Rough, edited in class");
    shoot("undo-redo");

    // Save as a world file (Ctrl+Shift+S), then open it again (Ctrl+O): the box, the title and the editor name
    // the file, and it learns the rough surface's optimal gait, 4/7 per step (the paper's Figure 10).
    const QString saved = QDir(shots).filePath(language + QStringLiteral("-my-rough.world.json"));
    QFile::remove(saved);
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, saved); });
    key(Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(saved); }, 10000)) << "the world was not saved";
    ASSERT_TRUE(waitFor([&] { return !window->isWindowModified(); }, 5000));
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, saved); });
    key(Qt::Key_O, Qt::ControlModifier);
    ASSERT_TRUE(waitFor([&] { return window->worldDocument()->path() == saved; }, 10000));
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), saved);
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentText(), QFileInfo(saved).fileName());
    EXPECT_EQ(session->choice().environmentParameters.value("table").toString(), saved);
    EXPECT_EQ(window->worldDocument()->world().rewards, rough->rewards);
    EXPECT_EQ(window->worldDocument()->world().name, "Rough, edited in class");
    EXPECT_TRUE(window->windowTitle().contains(QFileInfo(saved).fileName())) << window->windowTitle().toStdString();
    EXPECT_EQ(steps(), 0) << "learning starts over on the file";
    // The reward grid has had the keyboard since undo and redo, and keeps letters as a field does (F typed
    // there is no Full speed): Escape gives the keys back to the run, as the guide says.
    key(Qt::Key_F);
    processFor(200);
    EXPECT_EQ(steps(), 0) << "F typed on the reward grid drove the run";
    key(Qt::Key_Escape);
    key(Qt::Key_F);
    ASSERT_TRUE(waitFor(
        [&] {
            return window->valueTable()->hasCycle() &&
                   std::fabs(window->valueTable()->cycle().cycle.averageReward - 4.0 / 7) < 1e-3;
        },
        30000))
        << window->valueTable()->caption().toStdString() << " after " << steps() << " steps, γ "
        << session->choice().agentParameters.value("gamma").toDouble() << ", ε "
        << session->choice().agentParameters.value("epsilon").toDouble();
    key(Qt::Key_P);
    waitIdle();
    shoot("saved-and-reopened");

    // Q-learning, chosen in the Algorithm box; Q shows what it learned in the Q view.
    choose(window->setupPanel()->algorithmBox(), QStringLiteral("qlearning"));
    ASSERT_EQ(session->choice().agentId, "qlearning");
    key(Qt::Key_F);
    ASSERT_TRUE(waitFor([&] { return steps() > 20000; }, 30000));
    key(Qt::Key_P);
    waitIdle();
    window->valueTable()->setFocus();
    key(Qt::Key_Q);
    EXPECT_TRUE(window->valueTable()->showQ());
    shoot("q-learning", window->valueTable(), "value-table-q.png");
    key(Qt::Key_Q);

    // The neural V-function approximator: it learns V (a few hundred steps show the start of it).
    choose(window->setupPanel()->algorithmBox(), QStringLiteral("nnapprox"));
    ASSERT_EQ(session->choice().agentId, "nnapprox");
    key(Qt::Key_F);
    ASSERT_TRUE(waitFor([&] { return steps() >= 150; }, 60000));
    key(Qt::Key_P);
    waitIdle();
    shoot("neural-v", window->valueTable(), "value-table-nnapprox.png");

    // THE ROBOT STAGES: start a virtual robot from the robot panel, walk, download R and V, read the counter,
    // remote mode with Q-learning. They come with the robot panel's work and go here, before the exports.

    // Export the table and a chart, through File → Export and their file dialogs.
    const QString table = QDir(shots).filePath(language + QStringLiteral("-table.png"));
    QFile::remove(table);
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, table); });
    chooseMenu(*window, shown(kWindow, "&File"), shown(kWindow, "&Value table…"), shown(kWindow, "&Export…"));
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(table); }, 10000)) << "the table was not exported";
    const QImage exported(table);
    EXPECT_GE(exported.width(), 2 * 300) << "written at twice the screen's pixel ratio";
    const QString chart = QDir(shots).filePath(language + QStringLiteral("-curves.png"));
    const QString rewardChart = QDir(shots).filePath(language + QStringLiteral("-curves-reward.png"));
    QFile::remove(rewardChart);
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, chart); });
    chooseMenu(*window, shown(kWindow, "&File"), shown(kWindow, "&Learning curves…"), shown(kWindow, "&Export…"));
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(rewardChart); }, 10000)) << "the chart was not exported";
    EXPECT_FALSE(QImage(rewardChart).isNull());
    shoot("exported");

    std::printf("[%s] the lesson took %.1f s\n", GetParam(), lessonClock.elapsed() / 1000.0);
}

INSTANTIATE_TEST_SUITE_P(Languages, Lesson, ::testing::Values("en", "de"));

}  // namespace crawlerlab::gui::testing
