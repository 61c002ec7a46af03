// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/session/session_files.h"

#include <QFileDialog>
#include <QLocale>

#include "app/gui/session/learning_session.h"
#include "app/gui/world/save_places.h"
#include "app/gui/world/world_document.h"

namespace crawlerlab::gui {

namespace {
const QString kSessionFilter = QStringLiteral("*.session.json");
}  // namespace

SessionFiles::SessionFiles(LearningSession& session, const WorldDocument& document, QWidget* dialogParent)
    : QObject(dialogParent), session_(session), document_(document), dialogParent_(dialogParent) {}

QString SessionFiles::agentName() const {
    const AgentPlugin* plugin = session_.registry().agentPlugin(session_.choice().agentId);
    return plugin ? plugin->name() : session_.choice().agentId;
}

SessionFile SessionFiles::current() const {
    SessionFile file;
    file.choice = session_.choice();
    // The world inline when it differs from what the parameters name (edited and not saved as a file).
    if (document_.isModified() || file.choice.world) file.choice.world = document_.world();
    const RunSnapshot snapshot = session_.runner().snapshot();
    file.steps = snapshot.steps + session_.earlierSteps();
    file.episodes = snapshot.episodes + session_.earlierEpisodes();
    file.tables.values = snapshot.agent.values;
    file.tables.rewards = snapshot.agent.rewards;
    file.tables.q = snapshot.agent.q;
    file.tables.visited = snapshot.agent.visited;
    return file;
}

bool SessionFiles::saveTo(const QString& path) {
    QString error;
    if (!saveSession(current(), path, &error)) {
        emit errorOccurred(error);
        return false;
    }
    // Said where it stays in sight: an algorithm whose learning is not in the tables (the neural V-function's
    // network) starts again from step 0 when the session is reopened.
    if (!session_.canTakeTablesBack(current().tables)) {
        emit errorOccurred(tr("Session saved to %1, but without what %2 learned: it cannot take learned tables "
                              "back, so reopening the session restores the setup and learning starts again from "
                              "step 0")
                               .arg(path, agentName()));
        return true;
    }
    emit statusMessage(tr("Session saved to %1").arg(path));
    return true;
}

bool SessionFiles::saveAs() {
    const ParameterSet& parameters = session_.choice().environmentParameters;
    const QString source =
        parameters.value(QStringLiteral("world"), parameters.value(QStringLiteral("table"))).toString();
    const QString name = worldFileStem(document_, source) + QLatin1Char('-') + fileNamePart(session_.choice().agentId) +
                         QStringLiteral(".session.json");
    QString path = QFileDialog::getSaveFileName(dialogParent_, tr("Save session"), suggestedSavePath(name),
                                                tr("Sessions (%1)").arg(kSessionFilter));
    if (path.isEmpty()) return false;
    rememberSaveFolder(path);
    if (!path.endsWith(QLatin1String(".json"))) path += QStringLiteral(".session.json");
    return saveTo(path);
}

QString SessionFiles::askOpenPath() {
    return QFileDialog::getOpenFileName(dialogParent_, tr("Open session"), QString(),
                                        tr("Sessions (%1);;All files (*)").arg(kSessionFilter));
}

std::optional<SessionFile> SessionFiles::read(const QString& path) {
    QString error;
    std::optional<SessionFile> file = loadSession(path, &error);
    if (!file) emit errorOccurred(error);
    return file;
}

bool SessionFiles::restore(const SessionFile& file, const QString& path) {
    QString error;
    bool restored = true;
    const AgentSnapshot& tables = file.tables;
    if (!tables.values.empty() || !tables.q.empty()) restored = session_.restoreTables(tables, &error);
    if (!restored) {
        // Nothing learned came back, so the counters start from 0 as the algorithm does: a step count the
        // algorithm does not have would claim learning that is not there.
        session_.setEarlierCounts(0, 0);
        const QString why = error.isEmpty() ? tr("it cannot take learned tables back") : error;
        emit errorOccurred(tr("%1: the setup is restored, but not what %2 learned in the %3 steps saved (%4): it "
                              "starts again from step 0")
                               .arg(path, agentName(), QLocale().toString(file.steps), why));
        return false;
    }
    session_.setEarlierCounts(file.steps, file.episodes);
    emit statusMessage(tr("Session %1 reopened at step %2").arg(path, QLocale().toString(file.steps)));
    return true;
}

}  // namespace crawlerlab::gui
