// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The edited world's files: Save and Save As (atomic), the question about unsaved edits before they would be
// lost (Save, Discard, Cancel), the autosave of those edits and, after a session that did not close normally,
// their recovery. Not a widget: its dialogs open over `dialogParent`, and what happened is told by signals
// (the window shows errors in its banner and the rest in its status bar).
#include <QObject>
#include <functional>

#include "app/gui/world/world_autosave.h"

class QWidget;

namespace crawlerlab::gui {

class WorldDocument;

/** A world file, not a preset ("preset:NAME") or the reward-table crawler's built-in "flat" and "rough". */
bool isWorldFileSource(const QString& source);

class WorldFiles : public QObject {
    Q_OBJECT

public:
    /** Starts the run on a world (the window's part): true when it did. */
    using WorldOpener = std::function<bool(const AutosaveOrigin& world)>;

    /** `origin` names, at each autosave, the environment and source the edited world belongs to. */
    WorldFiles(WorldDocument& document, std::function<AutosaveOrigin()> origin, QWidget* dialogParent);

    /** Autosave of unsaved world edits (world_autosave.h). */
    WorldAutosave* autosave() const { return autosave_; }

    /** File → Open world file: the chosen path, empty when the dialog was cancelled. */
    QString askOpenPath();
    /** Saves the edited world to `path` (atomically); errorOccurred() on failure. */
    bool saveTo(const QString& path);
    /** Save: to the world's file, or Save As when it has none. */
    bool save();
    /** Asks for a file (.world.json is added), then saves there. */
    bool saveAs();

    /**
     * Asks what to do with unsaved world edits (Save, Discard, Cancel) before they would be lost;
     * true when the caller may go on. No question when there are none.
     */
    bool maybeKeepEdits();
    /** For closing the window: maybeKeepEdits(), and when it may close, nothing is left to recover. */
    bool mayClose();

    enum class RecoveryChoice { Ask, Recover, Discard };
    /** How offerRecovery() starts the run on the world the recovered edits belong to. */
    void setOpener(WorldOpener opener) { opener_ = std::move(opener); }
    /**
     * If a session that did not close normally left an autosave, asks whether to recover it (or takes
     * `choice`, for tests). Recovered, the world opens with its original file as unsaved edits; true then.
     */
    bool offerRecovery(RecoveryChoice choice = RecoveryChoice::Ask);

signals:
    /** The world is in `path` now: the run's world source and the window's title follow. */
    void saved(const QString& path);
    void errorOccurred(const QString& message);
    void statusMessage(const QString& message);

private:
    RecoveryChoice askAboutRecovery(const LeftAutosave& left);

    WorldDocument& document_;
    QWidget* dialogParent_;
    WorldAutosave* autosave_;
    WorldOpener opener_;
};

}  // namespace crawlerlab::gui
