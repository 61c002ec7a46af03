// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The controllers the window owns (world files, session files, exports) and what it does with their reports,
// the File menu's world and session entries with the recent files, and what opens a file: the menu, the
// command line and a file dropped on the window.
#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>

#include "app/gui/reports/experiment_dialog.h"
#include "app/gui/reports/exports.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/session/session_files.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/shortcut_guard.h"
#include "app/gui/window/window_settings.h"
#include "app/gui/world/world_chooser.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_files.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui {

void MainWindow::buildControllers() {
    worldFiles_ = new WorldFiles(
        *document_,
        [this] {
            return AutosaveOrigin{session_.choice().environmentId,
                                  session_.choice().environmentParameters.value(worldKey()).toString()};
        },
        this);
    // A recovered world starts the run on the file (or preset) it was edited from.
    worldFiles_->setOpener([this](const AutosaveOrigin& origin) {
        SessionChoice start = session_.choice();
        start.environmentId = origin.environmentId;
        const bool table = origin.environmentId == QLatin1String("crawler-table");
        start.environmentParameters = {{table ? QStringLiteral("table") : QStringLiteral("world"), origin.source}};
        start.world.reset();
        return startWith(start);
    });
    connect(worldFiles_, &WorldFiles::saved, this, &MainWindow::onWorldSaved);
    sessionFiles_ = new SessionFiles(session_, *document_, this);
    exports_ = new Exports(session_, *valueTable_, *curves_, this);
    exports_->setWorldName([this] { return worldTitle(); });
    // Errors go to the banner (and the status bar), everything else to the status bar.
    connect(worldFiles_, &WorldFiles::errorOccurred, this, &MainWindow::showError);
    connect(worldFiles_, &WorldFiles::statusMessage, this, &MainWindow::showStatus);
    connect(sessionFiles_, &SessionFiles::errorOccurred, this, &MainWindow::showError);
    connect(sessionFiles_, &SessionFiles::statusMessage, this, &MainWindow::showStatus);
    connect(exports_, &Exports::errorOccurred, this, &MainWindow::showError);
    connect(exports_, &Exports::statusMessage, this, &MainWindow::showStatus);
}

void MainWindow::buildFileMenu(QMenu* file) {
    QAction* open = file->addAction(tr("&Open world file…"));
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString path = worldFiles_->askOpenPath();
        if (!path.isEmpty() && openWorld(path)) rememberFile(path);
    });
    recentMenu_ = file->addMenu(tr("Open &recent"));
    recentMenu_->setToolTipsVisible(true);
    recentMenu_->setObjectName(QStringLiteral("recentMenu"));
    updateRecentMenu();
    QAction* save = file->addAction(tr("&Save world"));
    save->setShortcut(QKeySequence::Save);
    connect(save, &QAction::triggered, worldFiles_, &WorldFiles::save);
    QAction* saveAs = file->addAction(tr("Save world &as…"));
    saveAs->setShortcuts(standardKeys(QKeySequence::SaveAs, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
    connect(saveAs, &QAction::triggered, worldFiles_, &WorldFiles::saveAs);
    file->addSeparator();
    QAction* openSessionAction = file->addAction(tr("Open sessio&n…"));
    openSessionAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    connect(openSessionAction, &QAction::triggered, this, [this] {
        const QString path = sessionFiles_->askOpenPath();
        if (!path.isEmpty() && openSession(path)) rememberFile(path);
    });
    QAction* saveSessionAction = file->addAction(tr("Save sess&ion…"));
    connect(saveSessionAction, &QAction::triggered, sessionFiles_, &SessionFiles::saveAs);
    addActions({open, save, saveAs, openSessionAction});
}

void MainWindow::rememberFile(const QString& path) {
    addRecentFile(path);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        // The folder too: two "rough.world.json" (the teacher's and a student's) are told apart by it. A long one
        // is shortened in its middle, where the menu would otherwise grow past a projector's width.
        const QFileInfo file(path);
        const QString folder = fontMetrics().elidedText(QDir::toNativeSeparators(file.absolutePath()), Qt::ElideMiddle,
                                                        fontMetrics().averageCharWidth() * 48);
        QString name = file.fileName();
        QString where = folder;
        where.replace(QLatin1Char('&'), QLatin1String("&&"));
        name.replace(QLatin1Char('&'), QLatin1String("&&"));
        QAction* entry = recentMenu_->addAction(tr("&%1 %2 — %3").arg(i + 1).arg(name, where));
        entry->setToolTip(QDir::toNativeSeparators(path));
        entry->setData(path);
        connect(entry, &QAction::triggered, this, [this, path] { openFile(path); });
    }
    if (files.isEmpty()) recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
    recentMenu_->addSeparator();
    QAction* clear = recentMenu_->addAction(tr("&Clear the list"));
    clear->setEnabled(!files.isEmpty());
    connect(clear, &QAction::triggered, this, [this] {
        clearRecentFiles();
        updateRecentMenu();
    });
}

bool MainWindow::openFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        showError(tr("%1: cannot open the file: %2").arg(path, file.errorString()));
        return false;
    }
    // A session says so in its format field; anything else is read as a world, whose loader names what is wrong.
    const QByteArray head = file.read(4096);
    const bool session = path.endsWith(QLatin1String(".session.json")) || head.contains("\"crawlerlab.session\"");
    const bool opened = session ? openSession(path) : openWorld(QFileInfo(path).absoluteFilePath());
    if (opened) rememberFile(path);
    return opened;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() && urls.front().toLocalFile().endsWith(QLatin1String(".json")))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() != 1 || !urls.front().isLocalFile()) return;
    event->acceptProposedAction();
    openFile(urls.front().toLocalFile());
}

void MainWindow::onWorldSaved(const QString& path) {
    // The run's world is that file now: a Reset reloads what was saved, and the chooser lists it.
    const QString key = worldKey();
    if (!key.isEmpty()) {
        session_.setWorldSource(key, path);
        setupPanel_->worldChooser()->setCurrentSource(path);
        lastWorld_[session_.choice().environmentId] = path;
    }
    rememberFile(path);
    errorBanner_->dismiss();
    updateTitle();
}

bool MainWindow::openSession(const QString& path) {
    // Read and checked completely before anything changes: a broken file loses nothing.
    const std::optional<SessionFile> file = sessionFiles_->read(path);
    if (!file || !mayDiscardRun(QFileInfo(path).fileName()) || !worldFiles_->maybeKeepEdits() ||
        !startWith(file->choice))
        return false;
    {
        QSignalBlocker quiet(setupPanel_->seedBox());
        setupPanel_->seedBox()->setValue(static_cast<int>(file->choice.seed));
    }
    const bool restored = sessionFiles_->restore(*file, path);
    refreshNow();
    return restored;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!mayEndExperiment()) {
        event->ignore();
        return;
    }
    if (!worldFiles_->mayClose()) {
        event->ignore();
        return;
    }
    // The next start opens as this one closes: its size, place and docks.
    saveWindowLayout(saveGeometry(), saveState());
    event->accept();
}

bool MainWindow::mayEndExperiment() {
    // An experiment goes on when its dialog is closed; quitting would end it without a trace.
    if (!experimentDialog_ || !experimentDialog_->isRunning()) return true;
    const QProgressBar* progress = experimentDialog_->progressBar();
    QMessageBox box(QMessageBox::Question, tr("Quit during the experiment?"),
                    tr("An experiment is running in the background (%1 of %2 runs done). Quitting ends it, and "
                       "its results are lost.")
                        .arg(progress->value())
                        .arg(progress->maximum()),
                    QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("runningExperimentPrompt"));
    QPushButton* quit = box.addButton(tr("&Quit anyway"), QMessageBox::DestructiveRole);
    QPushButton* keep = box.addButton(tr("&Keep running"), QMessageBox::RejectRole);
    box.setDefaultButton(keep);
    box.exec();
    return box.clickedButton() == quit;
}

namespace {
// `defaults`, with the values `kept` has for the same keys.
ParameterSet withValuesOf(ParameterSet defaults, const ParameterSet& kept) {
    for (auto it = defaults.begin(); it != defaults.end(); ++it)
        if (kept.contains(it.key())) it.value() = kept.value(it.key());
    return defaults;
}
}  // namespace

// A Python agent's file, chosen in the setup panel's File row, and the same file read again after an edit.
bool MainWindow::chooseScript(const QString& file) {
    SessionChoice choice = session_.choice();
    const QString fileKey = QLatin1String(scriptFileKey());
    // The script's own parameters start at its defaults; the plugin's (the time limit) stay as they were.
    choice.agentParameters =
        withValuesOf(classroomAgentDefaults(*session_.registry().agentPlugin(choice.agentId)), choice.agentParameters);
    const QString kept = session_.choice().agentParameters.value(fileKey).toString();
    choice.agentParameters[fileKey] = file;
    if (!startWith(choice)) {
        // The File row shows the agent that still learns: the banner says so, or N would seem to run the refused one.
        if (!kept.isEmpty() && session_.choice().agentParameters.value(fileKey).toString() == kept) {
            QString message = errorBanner_->message();
            const qsizetype lineEnd = message.indexOf(QLatin1Char('\n'));
            message.insert(lineEnd < 0 ? message.size() : lineEnd,
                           tr(" (%1 goes on learning)").arg(QFileInfo(kept).fileName()));
            errorBanner_->showError(message);
        }
        return false;
    }
    statusBar()->showMessage(tr("Python agent %1: learning starts").arg(QFileInfo(file).fileName()));
    return true;
}

bool MainWindow::reloadScript() {
    SessionChoice choice = session_.choice();
    ScriptAgentPlugin* scripts = session_.registry().scriptAgentPlugin(choice.agentId);
    const QString file = choice.agentParameters.value(QLatin1String(scriptFileKey())).toString();
    if (!scripts || file.isEmpty()) return false;
    // The edited file may describe other parameters now: the values of those it still has are kept.
    QString error;
    const std::optional<ParameterDescriptions> described = scripts->scriptParameters(file, &error);
    if (!described) {
        showError(error);
        return false;
    }
    choice.agentParameters = withValuesOf(defaultParameters(*described), choice.agentParameters);
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("%1 reloaded: learning starts over").arg(QFileInfo(file).fileName()));
    return true;
}

}  // namespace crawlerlab::gui
