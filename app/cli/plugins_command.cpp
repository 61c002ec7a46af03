// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `plugins`: every plugin file found, with its id, kind, version and whether it loaded (and why not).
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "arguments.h"
#include "commands.h"
#include "plugin_setup.h"
#include "terminal_text.h"

namespace crawlerlab::cli {

int pluginsCommand(const QStringList& args) {
    const Arguments a(args, {}, {"json"});
    if (!a.positional().isEmpty())
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "plugins takes no arguments"));
    PluginSetup plugins;
    const QList<PluginRecord> records = plugins.registry().records();
    if (a.has("json")) {
        QJsonArray list;
        for (const PluginRecord& r : records)
            list.append(QJsonObject{{"id", r.id},
                                    {"kind", r.kind},
                                    {"name", r.name},
                                    {"version", r.version},
                                    {"file", r.file},
                                    {"status", r.status},
                                    {"reason", r.reason}});
        out(QString::fromUtf8(QJsonDocument(QJsonObject{{"plugins", list}}).toJson(QJsonDocument::Compact)) + "\n");
        return 0;
    }
    out(QString("%1 %2 %3 %4 %5\n").arg("id", -16).arg("kind", -12).arg("version", -9).arg("status", -8).arg("file"));
    for (const PluginRecord& r : records) {
        out(QString("%1 %2 %3 %4 %5\n")
                .arg(r.id.isEmpty() ? QString("-") : displayText(r.id), -16)
                .arg(r.kind.isEmpty() ? QString("-") : displayText(r.kind), -12)
                .arg(r.version.isEmpty() ? QString("-") : displayText(r.version), -9)
                .arg(r.status, -8)
                .arg(displayText(r.file)));
        if (!r.loaded()) out(QString("    reason: %1\n").arg(displayText(r.reason)));
    }
    return 0;
}

}  // namespace crawlerlab::cli
