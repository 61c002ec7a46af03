// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Fuzz target: a session file's bytes through parseSession(), as the GUI's
// File > Open session reads one. Besides crashes and sanitizer reports it
// checks that a failure names the file, and that a session that loads saves
// (sessionToJson) to text that loads as the same session and saves to the
// same text again, so a reopened lesson is the lesson that was saved.
#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "app/gui/session/session_file.h"
#include "fuzz/fuzz_targets.h"

namespace {

using crawlerlab::gui::SessionFile;

const QString kSource = QStringLiteral("fuzz.session.json");

[[noreturn]] void fail(const char* what, const QString& detail) {
    std::fprintf(stderr, "session_file_fuzzer: %s: %s\n", what, detail.toUtf8().constData());
    std::abort();
}

bool sameSession(const SessionFile& a, const SessionFile& b) {
    const auto& x = a.choice;
    const auto& y = b.choice;
    // Parameters compare as JSON: a number may come back as another QVariant type of the same value.
    return x.environmentId == y.environmentId && x.agentId == y.agentId && x.seed == y.seed &&
           QJsonObject::fromVariantMap(x.environmentParameters) ==
               QJsonObject::fromVariantMap(y.environmentParameters) &&
           QJsonObject::fromVariantMap(x.agentParameters) == QJsonObject::fromVariantMap(y.agentParameters) &&
           x.world.has_value() == y.world.has_value() && (!x.world || *x.world == *y.world) && a.steps == b.steps &&
           a.episodes == b.episodes && a.tables.values == b.tables.values && a.tables.rewards == b.tables.rewards &&
           a.tables.q == b.tables.q && a.tables.visited == b.tables.visited;
}

}  // namespace

void crawlerlab::fuzz::sessionFileOneInput(const uint8_t* data, size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QString error;
    const std::optional<SessionFile> session = crawlerlab::gui::parseSession(bytes, kSource, &error);
    if (!session) {
        if (error.isEmpty()) fail("parseSession() failed without an error message", QString());
        if (!error.startsWith(kSource)) fail("the error does not name the file", error);
        return;
    }
    // As in the world target: the largest worlds are too slow to save and reload at fuzzing speed.
    if (session->choice.world && session->choice.world->stateCount() > 256 * 256) return;
    const QByteArray saved = crawlerlab::gui::sessionToJson(*session);
    const std::optional<SessionFile> reread = crawlerlab::gui::parseSession(saved, kSource, &error);
    if (!reread) fail("a loaded session's saved text does not load", error);
    if (!sameSession(*session, *reread)) fail("a loaded session saves and reloads different", QString::fromUtf8(saved));
    if (crawlerlab::gui::sessionToJson(*reread) != saved)
        fail("saving the reloaded session gives other text", QString());
}

CRAWLERLAB_FUZZ_ENTRY(crawlerlab::fuzz::sessionFileOneInput)
