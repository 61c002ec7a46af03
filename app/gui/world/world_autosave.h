// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Autosave of unsaved world edits, so that a crash loses only the last few
// seconds of them. While the document has edits, the world is written
// (atomically) a few seconds after the last edit, and at most every few
// seconds while the edits go on, to <folder>/world-<pid>.autosave.json; the
// file goes away when the world is saved, the edits are discarded or the
// window closes normally. A file whose process is gone was left by a crash:
// the next window offers to recover it (MainWindow::offerRecovery).
#include <QObject>
#include <QTimer>
#include <functional>
#include <optional>

#include "sdk/world.h"

namespace crawlerlab::gui {

class WorldDocument;

/** Where the autosaved world came from, so it can go back there. */
struct AutosaveOrigin {
    QString environmentId;  ///< "gridworld" or "crawler-table"
    QString source;         ///< the environment's world parameter: a file path or preset:NAME
};

/** An autosave left by a session that did not close normally. */
struct LeftAutosave {
    QString file;  ///< the autosave itself
    AutosaveOrigin origin;
    World world;
    QString savedAt;  ///< local time of the autosave, for the question
};

class WorldAutosave : public QObject {
    Q_OBJECT

public:
    /** `origin` tells, at each autosave, which environment and source the world belongs to. */
    WorldAutosave(WorldDocument& document, std::function<AutosaveOrigin()> origin, QObject* parent = nullptr);

    /** QStandardPaths::AppLocalDataLocation/autosave (per user). */
    static QString defaultFolder();
    QString folder() const { return folder_; }
    /** For tests: another folder, and shorter delays. */
    void setFolder(const QString& folder);
    /** Written `quietMs` after the last edit, and no later than `longestMs` after the first unsaved one. */
    void setDelays(int quietMs, int longestMs);

    /** This window's autosave file (it exists only while there are unsaved edits). */
    QString file() const;
    /** Writes the autosave now (when there are unsaved edits); false and failed() when it cannot. */
    bool saveNow();
    /** Removes this window's autosave: the edits were saved or given up. */
    void remove();

    /** The newest autosave in the folder left by a process that is gone; nothing when there is none. */
    std::optional<LeftAutosave> findLeft() const;

signals:
    /** An autosave could not be written (a full disk): `message` names the file and why. */
    void failed(const QString& message);

private:
    void onModified(bool modified);
    void onEdited();

    WorldDocument& document_;
    std::function<AutosaveOrigin()> origin_;
    QString folder_;
    QTimer quiet_;    ///< restarted by every edit
    QTimer longest_;  ///< started by the first edit after a save, not restarted
};

}  // namespace crawlerlab::gui
