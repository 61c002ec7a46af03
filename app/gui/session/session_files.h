// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// File → Save session and Open session for the window: the whole setup with the learned tables written
// (atomically) and read back. Not a widget: its dialogs open over `dialogParent`, and what happened is told
// by signals (the window shows errors in its banner and the rest in its status bar). Reopening is shared
// with the window: read() checks the whole file first, the window starts its setup, restore() gives the
// learned tables and counters back.
#include <QObject>
#include <optional>

#include "app/gui/session/session_file.h"

class QWidget;

namespace crawlerlab::gui {

class LearningSession;
class WorldDocument;

class SessionFiles : public QObject {
    Q_OBJECT

public:
    SessionFiles(LearningSession& session, const WorldDocument& document, QWidget* dialogParent);

    /** The session as it would be saved now. */
    SessionFile current() const;

    /** Saves the whole setup with the learned tables; errorOccurred() on failure. */
    bool saveTo(const QString& path);
    /** Asks for a file (.session.json is added), then saves there. */
    bool saveAs();

    /** File → Open session: the chosen path, empty when the dialog was cancelled. */
    QString askOpenPath();
    /** Reads and checks `path` completely, so that a broken file changes nothing; errorOccurred() on failure. */
    std::optional<SessionFile> read(const QString& path);
    /** Once `file`'s setup is started: its learned tables and its step and episode counters. */
    bool restore(const SessionFile& file, const QString& path);

signals:
    void errorOccurred(const QString& message);
    void statusMessage(const QString& message);

private:
    /** The algorithm's name as its box shows it. */
    QString agentName() const;

    LearningSession& session_;
    const WorldDocument& document_;
    QWidget* dialogParent_;
};

}  // namespace crawlerlab::gui
