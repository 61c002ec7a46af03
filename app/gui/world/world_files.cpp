// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_files.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoStack>

#include "app/gui/world/save_places.h"
#include "app/gui/world/world_document.h"

namespace crawlerlab::gui {

namespace {
const QString kWorldFilter = QStringLiteral("*.world.json");
}  // namespace

bool isWorldFileSource(const QString& source) {
    return !source.isEmpty() && !source.startsWith(QLatin1String("preset:")) && source != QLatin1String("flat") &&
           source != QLatin1String("rough");
}

WorldFiles::WorldFiles(WorldDocument& document, std::function<AutosaveOrigin()> origin, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), dialogParent_(dialogParent) {
    autosave_ = new WorldAutosave(document_, std::move(origin), this);
    connect(autosave_, &WorldAutosave::failed, this, &WorldFiles::statusMessage);
}

QString WorldFiles::askOpenPath() {
    return QFileDialog::getOpenFileName(dialogParent_, tr("Open world file"), QString(),
                                        tr("World files (%1 *.json);;All files (*)").arg(kWorldFilter));
}

bool WorldFiles::saveTo(const QString& path) {
    QString error;
    if (!document_.save(path, &error)) {
        emit errorOccurred(error);
        return false;
    }
    emit saved(path);
    emit statusMessage(tr("World saved to %1").arg(path));
    return true;
}

bool WorldFiles::save() {
    if (document_.path().isEmpty()) return saveAs();
    return saveTo(document_.path());
}

bool WorldFiles::saveAs() {
    // Its own file, else a name from the world in the folder saved into last.
    const QString start = !document_.path().isEmpty()
                              ? document_.path()
                              : suggestedSavePath(worldFileStem(document_, QString()) + QStringLiteral(".world.json"));
    QString path =
        QFileDialog::getSaveFileName(dialogParent_, tr("Save world"), start, tr("World files (%1)").arg(kWorldFilter));
    if (path.isEmpty()) return false;
    rememberSaveFolder(path);
    if (!path.endsWith(QLatin1String(".json"))) path += QStringLiteral(".world.json");
    return saveTo(path);
}

bool WorldFiles::maybeKeepEdits() {
    if (!document_.isModified()) return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved world edits"),
                    tr("The world has edits that are not saved. Save them before they are lost?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, dialogParent_);
    box.setObjectName(QStringLiteral("unsavedChangesPrompt"));
    // Our own texts rather than Qt's: each button with its Alt key in every language (Qt's German "Verwerfen"
    // has none).
    box.button(QMessageBox::Save)->setText(tr("&Save"));
    box.button(QMessageBox::Discard)->setText(tr("&Discard"));
    box.button(QMessageBox::Cancel)->setText(tr("&Cancel"));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    if (answer == QMessageBox::Save) return save();
    if (answer == QMessageBox::Discard) {
        // Discarded: the document is clean again, so the next question is about new edits only.
        document_.undoStack()->setClean();
        return true;
    }
    return false;
}

bool WorldFiles::mayClose() {
    if (!maybeKeepEdits()) return false;
    // A normal close: nothing is left to recover (the edits were saved or given up).
    autosave_->remove();
    return true;
}

// Recovery of world edits autosaved by a session that did not close normally: the question (Recover /
// Discard), and the recovered world opened on its original file as unsaved edits, so that Save writes where
// it came from.
WorldFiles::RecoveryChoice WorldFiles::askAboutRecovery(const LeftAutosave& left) {
    const QString source = left.origin.source;
    const QString where = isWorldFileSource(source)
                              ? tr("Recovered, they open as unsaved edits of %1; Save writes them there.").arg(source)
                              : tr("Recovered, they open as unsaved edits; Save asks for a file.");
    QMessageBox box(
        QMessageBox::Question, tr("Recover unsaved world edits?"),
        tr("CrawlerLab did not close normally. The world \"%1\" has edits that were not "
           "saved (autosaved %2).\n\n%3")
            .arg(left.world.name.isEmpty() ? QFileInfo(source).fileName() : left.world.name, left.savedAt, where),
        QMessageBox::NoButton, dialogParent_);
    box.setObjectName(QStringLiteral("recoveryPrompt"));
    QPushButton* recover = box.addButton(tr("&Recover"), QMessageBox::AcceptRole);
    box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover ? RecoveryChoice::Recover : RecoveryChoice::Discard;
}

bool WorldFiles::offerRecovery(RecoveryChoice choice) {
    const std::optional<LeftAutosave> left = autosave_->findLeft();
    if (!left) return false;
    if (choice == RecoveryChoice::Ask) choice = askAboutRecovery(*left);
    if (choice == RecoveryChoice::Discard) {
        QFile::remove(left->file);
        emit statusMessage(tr("The autosaved world edits were discarded"));
        return false;
    }
    if (!maybeKeepEdits()) return false;
    // First the world as it was before the edits (its file, or the preset), then the edits as one undoable step.
    const bool table = left->origin.environmentId == QLatin1String("crawler-table");
    AutosaveOrigin start{table ? QStringLiteral("crawler-table") : QStringLiteral("gridworld"), left->origin.source};
    const bool fileGone = isWorldFileSource(start.source) && !QFileInfo::exists(start.source);
    if (start.source.isEmpty() || fileGone)
        start.source = table ? QStringLiteral("flat") : QStringLiteral("preset:flat");
    if (!opener_ || !opener_(start)) return false;
    document_.edit(left->world, tr("Recovered edits"));
    // Ours now: written under this window's name before the crashed session's file goes.
    autosave_->saveNow();
    QFile::remove(left->file);
    emit statusMessage(fileGone ? tr("Recovered the unsaved world edits; their file %1 is gone, so Save asks "
                                     "for a new one")
                                      .arg(left->origin.source)
                                : tr("Recovered the unsaved world edits (autosaved %1)").arg(left->savedAt));
    return true;
}

}  // namespace crawlerlab::gui
