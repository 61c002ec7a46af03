// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Recovery of world edits autosaved by a session that did not close normally:
// the question at start (Recover / Discard), and the recovered world opened on
// its original file as unsaved edits, so that Save writes where it came from.
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "app/gui/world_autosave.h"
#include "app/gui/world_document.h"

namespace crawlerlab::gui {

namespace {
bool isWorldFile(const QString& source) {
    return !source.isEmpty() && !source.startsWith(QLatin1String("preset:")) && source != QLatin1String("flat") &&
           source != QLatin1String("rough");
}

MainWindow::RecoveryChoice ask(QWidget* parent, const LeftAutosave& left) {
    const QString source = left.origin.source;
    const QString where =
        isWorldFile(source)
            ? MainWindow::tr("Recovered, they open as unsaved edits of %1; Save writes them there.").arg(source)
            : MainWindow::tr("Recovered, they open as unsaved edits; Save asks for a file.");
    QMessageBox box(
        QMessageBox::Question, MainWindow::tr("Recover unsaved world edits?"),
        MainWindow::tr("CrawlerLab did not close normally. The world \"%1\" has edits that were not "
                       "saved (autosaved %2).\n\n%3")
            .arg(left.world.name.isEmpty() ? QFileInfo(source).fileName() : left.world.name, left.savedAt, where),
        QMessageBox::NoButton, parent);
    box.setObjectName(QStringLiteral("recoveryPrompt"));
    QPushButton* recover = box.addButton(MainWindow::tr("Recover"), QMessageBox::AcceptRole);
    box.addButton(MainWindow::tr("Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover ? MainWindow::RecoveryChoice::Recover : MainWindow::RecoveryChoice::Discard;
}
}  // namespace

bool MainWindow::offerRecovery(RecoveryChoice choice) {
    const std::optional<LeftAutosave> left = autosave_->findLeft();
    if (!left) return false;
    if (choice == RecoveryChoice::Ask) choice = ask(this, *left);
    if (choice == RecoveryChoice::Discard) {
        QFile::remove(left->file);
        statusBar()->showMessage(tr("The autosaved world edits were discarded"));
        return false;
    }
    if (!maybeKeepEdits()) return false;
    // First the world as it was before the edits (its file, or the preset), then the edits as one undoable step.
    SessionChoice start = session_.choice();
    const bool table = left->origin.environmentId == QLatin1String("crawler-table");
    start.environmentId = table ? QStringLiteral("crawler-table") : QStringLiteral("gridworld");
    QString source = left->origin.source;
    const bool fileGone = isWorldFile(source) && !QFileInfo::exists(source);
    if (source.isEmpty() || fileGone) source = table ? QStringLiteral("flat") : QStringLiteral("preset:flat");
    start.environmentParameters = {{table ? QStringLiteral("table") : QStringLiteral("world"), source}};
    start.world.reset();
    if (!startWith(start)) return false;
    document_->edit(left->world, tr("Recovered edits"));
    // Ours now: written under this window's name before the crashed session's file goes.
    autosave_->saveNow();
    QFile::remove(left->file);
    statusBar()->showMessage(fileGone ? tr("Recovered the unsaved world edits; their file %1 is gone, so Save asks "
                                           "for a new one")
                                            .arg(left->origin.source)
                                      : tr("Recovered the unsaved world edits (autosaved %1)").arg(left->savedAt));
    return true;
}

}  // namespace crawlerlab::gui
