// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The workbench window, composed of app/gui's rooms: the setup panel on the left, the value table with the
// error banner and the run controls in the middle, the docks around them, and the menus. World files,
// session files and exports are the controllers' it owns; it shows what they report. Learning runs on the
// session's runner thread; a ~40 fps timer pulls its latest snapshot, so the window stays responsive at full
// speed and never waits for a step. Its default layout fits a 1024x768 projector with its frame, in English
// and German, and every combination of its docks fits 1280x800 (the docks scroll rather than grow the window).
#include <QHash>
#include <QMainWindow>
#include <QTimer>

#include "app/gui/session/learning_session.h"

class QDockWidget;
class QMenu;
class QToolButton;

namespace crawlerlab::gui {

class ErrorBanner;
class ExperimentDialog;
class Exports;
class LearningCurvesPanel;
class RobotPanel;
class RobotView;
class RunCommands;
class RunControls;
class SessionFiles;
class SetupPanel;
class ShortcutGuard;
class ValueTableView;
class WorldDocument;
class WorldEditorPanel;
class WorldFiles;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /** Reset asks before it discards a run of this many steps or more (below, it starts over at once). */
    static constexpr long long kAskBeforeResetSteps = 100000;

    explicit MainWindow(LearningSession& session, QWidget* parent = nullptr);
    ~MainWindow() override;

    /**
     * Starts `choice`. On failure the error is shown in the window's banner,
     * the previous run and the panels stay as they were, and false is returned.
     */
    bool startWith(const SessionChoice& choice);
    /** The classroom default (`world`, `algorithmId`, γ 0.95) as the program starts it. */
    bool startDefault(const QString& world, const QString& algorithmId);
    /**
     * Loads a world file or "preset:NAME" (flat and rough into the reward-table crawler, the others into the
     * grid world); an error is shown and changes nothing. Asks first while learning runs.
     */
    bool openWorld(const QString& source);
    /** Switches to `agentId`; an algorithm that runs scripts (the python plugin) first asks for its file. */
    bool chooseAlgorithm(const QString& agentId);
    /** Runs the script `file` with the current script algorithm (the python plugin), its parameters' defaults. */
    bool chooseScript(const QString& file);
    /** Reads the script in use again (after the student edited it) and starts learning over. */
    bool reloadScript();
    bool chooseEnvironment(const QString& environmentId);
    /** Starts the kinematic crawler on `surface` (carpet, table, snow, cs188) with the current algorithm. */
    bool chooseCrawler(const QString& surface);
    /** Reopens a session; a malformed file shows its error and changes nothing. Asks about unsaved edits. */
    bool openSession(const QString& path);
    /**
     * Opens what `path` is: a session file (*.session.json, or one whose format says so) or a world file. An
     * unreadable file shows why in the banner and changes nothing. The command line and drops come here.
     */
    bool openFile(const QString& path);
    /** Reset: the same setup again with the seed box's seed; learning starts over. */
    /** Starts over with the seed box's seed; a run of kAskBeforeResetSteps or more is asked about first. */
    void resetRun();
    /** Pulls the runner's snapshot now instead of at the next frame. */
    void refreshNow();
    /** View → Reset layout: the docks where they are at the first start, the window at its default size. */
    void resetLayout();
    /** The size, place and docks the window had when it was last closed (the program calls it at start). */
    void restoreLayout();
    /** The size the window opens at without a saved geometry: the screen's, within 1280x800, less its frame. */
    QSize defaultSize() const;
    /**
     * Shrinks the window, frame included, to its screen's available area where its minimum allows. Before the
     * first show the window's minimum is larger than once laid out (the run controls are in one row then).
     */
    void fitToScreen();
    /** Floating docks above the window and on the screen (restored before the window was shown, they were not). */
    void raiseFloatingDocks();

    LearningSession& session() { return session_; }
    /** Next, Run, Full speed and Pause. */
    RunCommands* runCommands() const { return runCommands_; }
    WorldFiles* worldFiles() const { return worldFiles_; }
    SessionFiles* sessionFiles() const { return sessionFiles_; }
    Exports* exports() const { return exports_; }
    /** The Run menu's experiment dialog, made on first use from the current setup (its button takes it again). */
    ExperimentDialog* experimentDialog();
    /** The status bar's experiment indicator: shown with the runs done while an experiment runs. */
    void showExperimentProgress();
    QToolButton* experimentIndicator() const { return experimentIndicator_; }

    SetupPanel* setupPanel() const { return setupPanel_; }
    ErrorBanner* errorBanner() const { return errorBanner_; }
    ValueTableView* valueTable() const { return valueTable_; }
    RunControls* runControls() const { return runControls_; }
    WorldDocument* worldDocument() const { return document_; }
    WorldEditorPanel* worldEditor() const { return editorPanel_; }
    RobotView* robotView() const { return robotView_; }
    /** Monitor mode: the robot link panel (View → Robot link), hidden at the start. */
    RobotPanel* robotPanel() const { return robotPanel_; }
    LearningCurvesPanel* curves() const { return curves_; }
    QDockWidget* editorDock() const { return editorDock_; }
    QDockWidget* robotDock() const { return robotDock_; }
    QDockWidget* robotLinkDock() const { return robotLinkDock_; }
    QDockWidget* curvesDock() const { return curvesDock_; }
    /** The docks in the View menu's order. */
    QList<QDockWidget*> docks() const;
    /** File → Open recent: the entries shown. */
    QMenu* recentMenu() const { return recentMenu_; }
    /** The Help menu's About text: the versions of CrawlerLab, Qt and a connected robot's firmware. */
    QString aboutText() const;

protected:
    void closeEvent(QCloseEvent* event) override;
    /** At the first show: a window wider or higher than its screen is brought back onto it (fitToScreen). */
    void showEvent(QShowEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildControllers();
    void buildMenus();
    void buildFileMenu(QMenu* file);
    void buildExportMenu(QMenu* file);
    void buildEditMenu();
    void buildViewMenu();
    void buildHelpMenu();
    void buildExperimentAction(QMenu* run);
    void buildDocks();
    void buildRobotDocks();
    void buildCurvesDock();
    void placeDocks();
    void updateRecentMenu();
    void rememberFile(const QString& path);
    void showShortcuts();
    void showUserGuide();
    /** The guide at `path` in a viewer of the window's own, where no program opens it. */
    void showGuideHere(const QString& path);
    void syncDocument();
    void onWorldEdited(const World& world, bool structural);
    void onWorldSaved(const QString& path);
    void updateTitle();
    /** The world that learns as the title bar names it: "Flat surface (myrough.world.json)". */
    QString worldTitle() const;
    /** A suggested export file name: the world's and the algorithm's parts, then `what` ("value-table.png"). */
    QString exportName(const QString& what) const;
    QString worldKey() const;
    void showChoice();
    void onFrame();
    /** The note and the steps done while the runner's plugin call stands still (StuckCallWatch). */
    void showStuckCall(const RunSnapshot& snapshot);
    /** True, with the note, when a command that waits for the runner cannot be done now: a call stands still. */
    bool refusedWhileStuck();
    void onAgentParameterChanged(const QString& key, const QVariant& value);
    void onEnvironmentParameterChanged();
    bool restartsLearning(const QString& agentKey) const;
    /** While learning runs: asks whether to start over on `what`, which would discard the run. */
    bool mayDiscardRun(const QString& what);
    void onRunFailed(const QString& message);
    void showError(const QString& message);
    /** True when no experiment runs in the background, or the user agrees to end it (quitting). */
    bool mayEndExperiment();
    void showStatus(const QString& message);

    LearningSession& session_;
    QTimer frameTimer_;
    SetupPanel* setupPanel_ = nullptr;
    ErrorBanner* errorBanner_ = nullptr;
    ValueTableView* valueTable_ = nullptr;
    RunControls* runControls_ = nullptr;
    RunCommands* runCommands_ = nullptr;
    ShortcutGuard* shortcutGuard_ = nullptr;
    QAction* showQAction_ = nullptr;
    WorldDocument* document_ = nullptr;
    WorldEditorPanel* editorPanel_ = nullptr;
    RobotView* robotView_ = nullptr;
    RobotPanel* robotPanel_ = nullptr;
    LearningCurvesPanel* curves_ = nullptr;
    QDockWidget* editorDock_ = nullptr;
    QDockWidget* robotDock_ = nullptr;
    QDockWidget* robotLinkDock_ = nullptr;
    QDockWidget* curvesDock_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    WorldFiles* worldFiles_ = nullptr;
    SessionFiles* sessionFiles_ = nullptr;
    Exports* exports_ = nullptr;
    ExperimentDialog* experimentDialog_ = nullptr;
    QToolButton* experimentIndicator_ = nullptr;  // in the status bar while an experiment runs
    QByteArray defaultLayout_;           ///< saveState() of the docks as first placed, for View → Reset layout
    QHash<QString, QString> lastWorld_;  ///< per environment kind, the world it learned on last
    bool fitted_ = false;                ///< fitToScreen has been called once, after the first show
    long long shownSteps_ = -1;
    QString shownStuckNote_;
    bool takingBackAnEdit_ = false;  ///< undoing a structural edit refused while a plugin call is stuck
};

}  // namespace crawlerlab::gui
