// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Loading and saving world files, and the presets shipped inside the library
// as Qt resources (sdk/CMakeLists.txt embeds worlds/*.world.json).
#include "sdk/world_file.h"

#include <QCoreApplication>
#include <QDir>

#include "sdk/atomic_save.h"
#include "sdk/input_file.h"

namespace crawlerlab {

namespace {

const char kPresetPrefix[] = "preset:";
const char kPresetDir[] = ":/crawlerlab/worlds";
const char kSuffix[] = ".world.json";

// World files are small; anything this large is not one, and reading it whole could exhaust memory.
const qint64 kMaxFileSize = 256 * 1024 * 1024;

void setError(QString* error, const QString& text) {
    if (error) *error = text;
}

std::optional<World> readFile(const QString& path, const QString& source, QString* error) {
    QString reason;
    // "-" is standard input, read with the same bound (a pipe has no size to check beforehand).
    const std::optional<QByteArray> text = path == QLatin1String("-") ? readStandardInput(kMaxFileSize, &reason)
                                                                      : readInputFile(path, kMaxFileSize, &reason);
    if (!text) {
        setError(error, source + QCoreApplication::translate("WorldFile", ": cannot read: ") + reason);
        return std::nullopt;
    }
    return parseWorld(*text, source, error);
}

}  // namespace

QStringList presetNames() {
    QStringList names;
    const QStringList files = QDir(QLatin1String(kPresetDir))
                                  .entryList({QLatin1String("*") + QLatin1String(kSuffix)}, QDir::Files, QDir::Name);
    for (const QString& f : files) names << f.left(f.size() - static_cast<int>(qstrlen(kSuffix)));
    return names;
}

std::optional<World> loadWorld(const QString& pathOrPreset, QString* error) {
    if (!pathOrPreset.startsWith(QLatin1String(kPresetPrefix))) return readFile(pathOrPreset, pathOrPreset, error);
    const QString name = pathOrPreset.mid(static_cast<int>(qstrlen(kPresetPrefix)));
    const QStringList known = presetNames();
    if (!known.contains(name)) {
        setError(error, pathOrPreset + QCoreApplication::translate("WorldFile", ": unknown preset (known presets: ") +
                            known.join(QStringLiteral(", ")) + QLatin1Char(')'));
        return std::nullopt;
    }
    return readFile(QLatin1String(kPresetDir) + QLatin1Char('/') + name + QLatin1String(kSuffix), pathOrPreset, error);
}

bool saveWorld(const World& world, const QString& path, QString* error) {
    const QByteArray text = worldToJson(world);
    // A world that would not load again (a NaN reward, a start on a wall) is refused
    // here, where the student can still fix it, rather than on the next load.
    QString invalid;
    const std::optional<World> reread = parseWorld(text, path, &invalid);
    if (!reread) {
        setError(error, QCoreApplication::translate("WorldFile", "not saved: ") + invalid);
        return false;
    }
    if (*reread != world) {
        setError(error, path + QCoreApplication::translate("WorldFile",
                                                           ": not saved: the format cannot express this world exactly "
                                                           "(is the start on a wall, terminal or cliff cell?)"));
        return false;
    }
    QString reason;
    if (!writeFileAtomically(path, text, &reason)) {
        setError(error, path + QCoreApplication::translate("WorldFile", ": cannot write: ") + reason);
        return false;
    }
    if (error) error->clear();
    return true;
}

}  // namespace crawlerlab
