// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_autosave.h"

#include <signal.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <cerrno>

#include "app/gui/world/world_document.h"
#include "sdk/atomic_save.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui {

namespace {
const char kFormat[] = "crawlerlab.autosave";
const int kVersion = 1;
// "A few seconds": the most a crash can lose while editing, against writing a file on every click.
const int kQuietMs = 3000;
const int kLongestMs = 10000;
const QString kPrefix = QStringLiteral("world-");
const QString kSuffix = QStringLiteral(".autosave.json");

// The process that wrote `fileName` ("world-<pid>.autosave.json"); 0 when the name is not one of ours.
qint64 writerOf(const QString& fileName) {
    if (!fileName.startsWith(kPrefix) || !fileName.endsWith(kSuffix)) return 0;
    bool ok = false;
    const qint64 pid = fileName.mid(kPrefix.size(), fileName.size() - kPrefix.size() - kSuffix.size()).toLongLong(&ok);
    return ok ? pid : 0;
}

// The writer is gone: there is no such process (kill says ESRCH; EPERM is another user's, alive), or it is a
// zombie that only waits for its parent to collect it (killed, not yet reaped), or Linux has since given its
// number to another program (the executable's name is not ours).
bool processIsGone(qint64 pid) {
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly)) return false;
    // "pid (name) state ...": the name may hold spaces and parentheses, the state follows the last ')'.
    const QByteArray fields = stat.readAll();
    const qsizetype nameEnd = fields.lastIndexOf(')');
    const char state = nameEnd >= 0 && nameEnd + 2 < fields.size() ? fields.at(nameEnd + 2) : '?';
    if (state == 'Z' || state == 'X') return true;
    QString executable = QFileInfo(QStringLiteral("/proc/%1/exe").arg(pid)).symLinkTarget();
    if (executable.isEmpty()) return false;          // not ours to read: cannot tell, so taken as alive
    executable.remove(QLatin1String(" (deleted)"));  // a program rebuilt or upgraded while it runs
    return QFileInfo(executable).fileName() != QFileInfo(QCoreApplication::applicationFilePath()).fileName();
}

std::optional<LeftAutosave> readLeft(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
    const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kFormat) ||
        root.value(QStringLiteral("version")).toInt() != kVersion)
        return std::nullopt;
    const QByteArray worldText = QJsonDocument(root.value(QStringLiteral("world")).toObject()).toJson();
    std::optional<World> world = parseWorld(worldText, path, nullptr);
    if (!world) return std::nullopt;
    LeftAutosave left;
    left.file = path;
    left.origin.environmentId = root.value(QStringLiteral("environment")).toString();
    left.origin.source = root.value(QStringLiteral("source")).toString();
    left.world = std::move(*world);
    left.savedAt = QDateTime::fromString(root.value(QStringLiteral("saved_at")).toString(), Qt::ISODate)
                       .toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    return left;
}
}  // namespace

WorldAutosave::WorldAutosave(WorldDocument& document, std::function<AutosaveOrigin()> origin, QObject* parent)
    : QObject(parent), document_(document), origin_(std::move(origin)), folder_(defaultFolder()) {
    for (QTimer* timer : {&quiet_, &longest_}) {
        timer->setSingleShot(true);
        connect(timer, &QTimer::timeout, this, &WorldAutosave::saveNow);
    }
    setDelays(kQuietMs, kLongestMs);
    // edited() comes before the undo stack's clean state changes, so an undo back to the saved world
    // starts the timers and modifiedChanged(false) then stops them and removes the file.
    connect(&document_, &WorldDocument::edited, this, &WorldAutosave::onEdited);
    connect(&document_, &WorldDocument::modifiedChanged, this, &WorldAutosave::onModified);
}

QString WorldAutosave::defaultFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/autosave");
}

void WorldAutosave::setFolder(const QString& folder) {
    remove();
    folder_ = folder;
}

void WorldAutosave::setDelays(int quietMs, int longestMs) {
    quiet_.setInterval(quietMs);
    longest_.setInterval(longestMs);
}

QString WorldAutosave::file() const {
    return QDir(folder_).filePath(kPrefix + QString::number(QCoreApplication::applicationPid()) + kSuffix);
}

void WorldAutosave::onEdited() {
    quiet_.start();
    if (!longest_.isActive()) longest_.start();
}

void WorldAutosave::onModified(bool modified) {
    if (!modified) remove();
}

bool WorldAutosave::saveNow() {
    quiet_.stop();
    longest_.stop();
    if (!document_.isModified()) return true;
    const AutosaveOrigin origin = origin_ ? origin_() : AutosaveOrigin();
    const QJsonObject root{{QStringLiteral("format"), QLatin1String(kFormat)},
                           {QStringLiteral("version"), kVersion},
                           {QStringLiteral("environment"), origin.environmentId},
                           {QStringLiteral("source"), origin.source},
                           {QStringLiteral("saved_at"), QDateTime::currentDateTime().toString(Qt::ISODate)},
                           {QStringLiteral("world"), QJsonDocument::fromJson(worldToJson(document_.world())).object()}};
    QString reason;
    if (!QDir().mkpath(folder_)) reason = tr("cannot create the folder");
    if (reason.isEmpty() && writeFileAtomically(file(), QJsonDocument(root).toJson(), &reason)) return true;
    emit failed(tr("The autosave %1 could not be written: %2").arg(file(), reason));
    return false;
}

void WorldAutosave::remove() {
    quiet_.stop();
    longest_.stop();
    QFile::remove(file());
}

std::optional<LeftAutosave> WorldAutosave::findLeft() const {
    const QFileInfoList files =
        QDir(folder_).entryInfoList({kPrefix + QLatin1Char('*') + kSuffix}, QDir::Files, QDir::Time);
    for (const QFileInfo& info : files) {  // newest first
        const qint64 writer = writerOf(info.fileName());
        if (writer <= 0 || writer == QCoreApplication::applicationPid() || !processIsGone(writer)) continue;
        if (std::optional<LeftAutosave> left = readLeft(info.filePath())) return left;
    }
    return std::nullopt;
}

}  // namespace crawlerlab::gui
