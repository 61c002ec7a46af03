// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Session files (*.session.json): a whole setup to reopen in class. The
// environment plugin and its parameters (with the edited world inline when it
// was edited), the algorithm plugin and its parameters, the seed, the run's
// step and episode counters, and the learned tables (V, learned R, Q, visited).
#include <QByteArray>
#include <QString>
#include <optional>

#include "app/gui/session/session_choice.h"
#include "sdk/plugin/agent.h"

namespace crawlerlab::gui {

struct SessionFile {
    SessionChoice choice;  ///< choice.world: the edited world, when there was one
    long long steps = 0;
    long long episodes = 0;
    AgentSnapshot tables;  ///< values, rewards, q, visited; the other fields are not saved
};

/** The session as JSON ("format": "crawlerlab.session", "version": 1). */
QByteArray sessionToJson(const SessionFile& session);

/**
 * Reads a session file's text; on failure returns nothing and sets `error` to
 * one line naming `source` and what was wrong.
 */
std::optional<SessionFile> parseSession(const QByteArray& json, const QString& source, QString* error);

/** Reads `path`; nothing and `error` when it cannot be read or parsed. */
std::optional<SessionFile> loadSession(const QString& path, QString* error);

/** Writes atomically (QSaveFile), as world files are written. */
bool saveSession(const SessionFile& session, const QString& path, QString* error);

}  // namespace crawlerlab::gui
