// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/save_places.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>

#include "app/gui/world/world_document.h"

namespace crawlerlab::gui {

namespace {
const QString kSaveFolderKey = QStringLiteral("files/saveFolder");
}  // namespace

QSettings userSettings() {
    return QSettings(QSettings::NativeFormat, QSettings::UserScope, QStringLiteral("CrawlerLab"),
                     QStringLiteral("crawlerlab"));
}

QString suggestedSavePath(const QString& fileName) {
    QString folder = userSettings().value(kSaveFolderKey).toString();
    // A remembered folder that is gone (a USB stick pulled) falls back like a first start.
    if (folder.isEmpty() || !QFileInfo(folder).isDir())
        folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (folder.isEmpty() || !QFileInfo(folder).isDir()) folder = QDir::homePath();
    return QDir(folder).filePath(fileName);
}

void rememberSaveFolder(const QString& savedPath) {
    if (savedPath.isEmpty()) return;
    QSettings settings = userSettings();
    settings.setValue(kSaveFolderKey, QFileInfo(savedPath).absolutePath());
    settings.sync();
}

QString fileNamePart(const QString& text) {
    QString part = text.toLower();
    part.replace(QRegularExpression(QStringLiteral("[^\\w.]+"), QRegularExpression::UseUnicodePropertiesOption),
                 QStringLiteral("-"));
    part.replace(QRegularExpression(QStringLiteral("^[-.]+|[-.]+$")), QString());
    return part.left(60);
}

QString worldFileStem(const WorldDocument& document, const QString& source) {
    QString stem;
    if (!document.path().isEmpty()) {
        stem = QFileInfo(document.path()).fileName();
        stem.remove(QRegularExpression(QStringLiteral("(\\.world)?\\.json$")));
    } else if (source.startsWith(QLatin1String("preset:"))) {
        stem = source.mid(7);
    } else if (!source.isEmpty()) {
        stem = QFileInfo(source).fileName().remove(QRegularExpression(QStringLiteral("(\\.world)?\\.json$")));
    } else {
        stem = document.world().name;
    }
    stem = fileNamePart(stem);
    return stem.isEmpty() ? QStringLiteral("world") : stem;
}

}  // namespace crawlerlab::gui
