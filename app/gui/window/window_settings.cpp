// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/window_settings.h"

#include <QFileInfo>

namespace crawlerlab::gui {

namespace {
const QString kRecentKey = QStringLiteral("files/recent");
const QString kPortsKey = QStringLiteral("robot/ports");
const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kLayoutKey = QStringLiteral("window/layout");
}  // namespace

QStringList recentFiles() {
    QStringList files;
    for (const QString& path : userSettings().value(kRecentKey).toStringList())
        if (QFileInfo::exists(path) && !files.contains(path)) files.append(path);
    return files;
}

void addRecentFile(const QString& path, int limit) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList files = userSettings().value(kRecentKey).toStringList();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > limit) files.removeLast();
    QSettings settings = userSettings();
    settings.setValue(kRecentKey, files);
    settings.sync();
}

void clearRecentFiles() {
    QSettings settings = userSettings();
    settings.remove(kRecentKey);
    settings.sync();
}

QStringList rememberedPorts() {
    return userSettings().value(kPortsKey).toStringList();
}

void setRememberedPorts(const QStringList& ports) {
    QSettings settings = userSettings();
    settings.setValue(kPortsKey, ports);
    settings.sync();
}

QByteArray savedGeometry() {
    return userSettings().value(kGeometryKey).toByteArray();
}

QByteArray savedLayout() {
    return userSettings().value(kLayoutKey).toByteArray();
}

void saveWindowLayout(const QByteArray& geometry, const QByteArray& layout) {
    QSettings settings = userSettings();
    settings.setValue(kGeometryKey, geometry);
    settings.setValue(kLayoutKey, layout);
    settings.sync();
}

void forgetWindowLayout() {
    QSettings settings = userSettings();
    settings.remove(kGeometryKey);
    settings.remove(kLayoutKey);
    settings.sync();
}

}  // namespace crawlerlab::gui
