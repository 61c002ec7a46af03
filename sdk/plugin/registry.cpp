// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/plugin/registry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>
#include <QStandardPaths>
#include <algorithm>
#include <exception>

#include "sdk/plugin/plugin_call_board.h"
#include "sdk/plugin/script_agent.h"

#if defined(Q_OS_UNIX)
#include <dlfcn.h>
#endif

namespace crawlerlab {

struct PluginRegistry::Entry {
    PluginRecord record;
    // Kept alive for loaded plugins, so their root objects stay valid; never unloaded, because objects
    // created by a plugin (agents, environments) may outlive the registry's view of them.
    std::unique_ptr<QPluginLoader> loader;
    AgentPlugin* agent = nullptr;
    EnvironmentPlugin* environment = nullptr;
    ScriptAgentPlugin* script = nullptr;  ///< an agent plugin that runs script files, or null
};

namespace {

QString kindForIid(const QString& iid) {
    if (iid == QLatin1String(CRAWLERLAB_AGENT_PLUGIN_IID)) return QStringLiteral("agent");
    if (iid == QLatin1String(CRAWLERLAB_ENVIRONMENT_PLUGIN_IID)) return QStringLiteral("environment");
    return QString();
}

// Runs the factory once with its defaults: a plugin that cannot make an object is not usable, and it is
// better to say so in the list than when a student starts a run.
// `marks` name the file on the shared board, so that a crash inside one of these calls names it too.
template <typename Factory>
QString tryCreate(const Factory* factory, const QString& metadataId, plugin_calls::CallMarks& marks) {
    const char* call = "id";  // the call that threw, for the reason
    const auto calling = [&](const char* function) {
        call = function;
        marks.enter(plugin_calls::Callee::PluginFile, function, plugin_calls::Phase::Loading, 0);
    };
    try {
        calling("id");
        // The metadata id is what the registry was judged by; the object must agree, or lookups would lie.
        const QString id = factory->id();
        if (id != metadataId) return QStringLiteral("id() returns '%1' but plugin.json says '%2'").arg(id, metadataId);
        calling("parameters");
        const ParameterSet defaults = defaultParameters(factory->parameters());
        calling("create");
        QString error;
        const auto object = factory->create(defaults, &error);
        if (!object) return QStringLiteral("create() returned null%1").arg(error.isEmpty() ? QString() : ": " + error);
        return QString();
    } catch (const std::exception& e) {
        return QStringLiteral("%1() threw: %2").arg(QLatin1String(call), QString::fromLocal8Bit(e.what()));
    } catch (...) {
        return QStringLiteral("%1() threw an unknown exception").arg(QLatin1String(call));
    }
}

// The folder this SDK library was loaded from, or empty: a program without an application object (a Python
// process that imported the crawlerlab module) finds the installed plugins relative to the library instead.
QString sdkLibraryFolder() {
#if defined(Q_OS_UNIX)
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&sdkLibraryFolder), &info) && info.dli_fname)
        return QFileInfo(QString::fromLocal8Bit(info.dli_fname)).absolutePath();
#endif
    return QString();
}

}  // namespace

PluginRegistry::PluginRegistry() : searchPaths_(defaultSearchPaths()) {}

PluginRegistry::~PluginRegistry() = default;

QStringList PluginRegistry::defaultSearchPaths() {
    QStringList folders;
    // applicationDirPath() needs an application object; a library user without one still gets the rest.
    if (QCoreApplication::instance()) {
        const QString appDir = QCoreApplication::applicationDirPath();
        folders << appDir << appDir + QStringLiteral("/plugins")
                << QDir::cleanPath(appDir + QStringLiteral("/" CRAWLERLAB_BINDIR_TO_PLUGINDIR));
    }
    const QString libraryDir = sdkLibraryFolder();
    if (!libraryDir.isEmpty()) {
        const QString installed = QDir::cleanPath(libraryDir + QStringLiteral("/" CRAWLERLAB_LIBDIR_TO_PLUGINDIR));
        if (!folders.contains(installed)) folders << installed;
    }
    // One per-user folder for every program (the CLI, the GUI, Python), whatever its application name.
    const QString userData = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    if (!userData.isEmpty()) folders << userData + QStringLiteral("/crawlerlab/plugins");
    const QString extra = qEnvironmentVariable("CRAWLERLAB_PLUGIN_PATH");
    for (const QString& folder : extra.split(QLatin1Char(':'), Qt::SkipEmptyParts)) folders << folder;
    return folders;
}

void PluginRegistry::setSearchPaths(const QStringList& folders) {
    searchPaths_ = folders;
}

QStringList PluginRegistry::searchPaths() const {
    return searchPaths_;
}

void PluginRegistry::scan() {
    QStringList seen;
    for (const QString& folder : searchPaths_) {
        const QDir dir(folder);
        if (!dir.exists()) continue;
        const QFileInfoList files = dir.entryInfoList(QDir::Files, QDir::Name);
        for (const QFileInfo& info : files) {
            const QString file = info.canonicalFilePath();
            // The same folder may be named twice (the executable's folder, and again in the path variable).
            if (file.isEmpty() || seen.contains(file) || !QLibrary::isLibrary(file)) continue;
            seen << file;
            if (!recordForFile(file)) inspect(file);
        }
    }
}

PluginRecord PluginRegistry::scanFile(const QString& path) {
    const QFileInfo info(path);
    const QString file = info.canonicalFilePath();
    if (file.isEmpty()) {
        PluginRecord missing;
        missing.file = path;
        missing.status = QStringLiteral("failed");
        missing.reason = QStringLiteral("no such file");
        return missing;
    }
    if (!recordForFile(file)) inspect(file);
    return *recordForFile(file);
}

void PluginRegistry::inspect(const QString& file) {
    auto entry = std::make_unique<Entry>();
    PluginRecord& r = entry->record;
    r.file = file;
    r.status = QStringLiteral("failed");
    auto failWith = [&](const QString& reason) {
        r.reason = reason;
        entries_.push_back(std::move(entry));
    };

    auto loader = std::make_unique<QPluginLoader>(file);
    // Qt reads the metadata from the file without loading it, so nothing below runs plugin code until instance().
    const QJsonObject meta = loader->metaData();
    if (meta.isEmpty()) {
        const QString why = loader->errorString();
        return failWith(QStringLiteral("not a Qt plugin (no plugin metadata)%1")
                            .arg(why.isEmpty() || why == QLatin1String("Unknown error") ? QString() : ": " + why));
    }
    const QJsonObject data = meta.value(QStringLiteral("MetaData")).toObject();
    r.id = data.value(QStringLiteral("id")).toString();
    r.kind = data.value(QStringLiteral("kind")).toString();
    r.name = data.value(QStringLiteral("name")).toString();
    r.version = data.value(QStringLiteral("version")).toString();

    const QString iid = meta.value(QStringLiteral("IID")).toString();
    const QString iidKind = kindForIid(iid);
    if (iidKind.isEmpty())
        return failWith(QStringLiteral("wrong IID '%1' (expected '%2' or '%3')")
                            .arg(iid, QLatin1String(CRAWLERLAB_AGENT_PLUGIN_IID),
                                 QLatin1String(CRAWLERLAB_ENVIRONMENT_PLUGIN_IID)));
    const QJsonValue apiVersion = data.value(QStringLiteral("apiVersion"));
    if (!apiVersion.isDouble())
        return failWith(
            QStringLiteral("plugin.json has no apiVersion (expected %1)").arg(CRAWLERLAB_PLUGIN_API_VERSION));
    if (apiVersion.toInt() != CRAWLERLAB_PLUGIN_API_VERSION)
        return failWith(QStringLiteral("API version mismatch: plugin has %1, CrawlerLab has %2")
                            .arg(apiVersion.toInt())
                            .arg(CRAWLERLAB_PLUGIN_API_VERSION));
    if (r.id.isEmpty()) return failWith(QStringLiteral("plugin.json has no id"));
    if (r.kind.isEmpty()) return failWith(QStringLiteral("plugin.json has no kind (agent or environment)"));
    if (r.kind != iidKind)
        return failWith(
            QStringLiteral("plugin.json says kind '%1' but the IID is that of an %2 plugin").arg(r.kind, iidKind));
    if (idTaken(r.id)) {
        const auto first = std::find_if(entries_.cbegin(), entries_.cend(),
                                        [&](const auto& e) { return e->record.loaded() && e->record.id == r.id; });
        return failWith(QStringLiteral("duplicate id '%1', already loaded from %2").arg(r.id, (*first)->record.file));
    }

    // Loading runs the plugin's static constructors: the first of its code to run.
    plugin_calls::CallMarks marks;
    marks.setNames(file, QString());
    const plugin_calls::LeaveAtEnd leave(marks);
    marks.enter(plugin_calls::Callee::PluginFile, "load", plugin_calls::Phase::Loading, 0);
    QObject* root = loader->instance();
    if (!root) return failWith(QStringLiteral("cannot load: %1").arg(loader->errorString()));
    QString problem;
    if (r.kind == QLatin1String("agent")) {
        entry->agent = qobject_cast<AgentPlugin*>(root);
        entry->script = qobject_cast<ScriptAgentPlugin*>(root);
        problem =
            entry->agent ? tryCreate(entry->agent, r.id, marks) : QStringLiteral("the plugin object is not an AgentPlugin");
    } else {
        entry->environment = qobject_cast<EnvironmentPlugin*>(root);
        problem = entry->environment ? tryCreate(entry->environment, r.id, marks)
                                     : QStringLiteral("the plugin object is not an EnvironmentPlugin");
    }
    if (!problem.isEmpty()) {
        entry->agent = nullptr;
        entry->environment = nullptr;
        entry->script = nullptr;
        return failWith(problem);
    }
    r.status = QStringLiteral("loaded");
    entry->loader = std::move(loader);
    entries_.push_back(std::move(entry));
}

bool PluginRegistry::idTaken(const QString& id) const {
    return std::any_of(entries_.cbegin(), entries_.cend(),
                       [&](const auto& e) { return e->record.loaded() && e->record.id == id; });
}

QList<PluginRecord> PluginRegistry::records() const {
    QList<PluginRecord> list;
    for (const auto& e : entries_) list << e->record;
    return list;
}

const PluginRecord* PluginRegistry::recordForFile(const QString& file) const {
    for (const auto& e : entries_)
        if (e->record.file == file) return &e->record;
    return nullptr;
}

QStringList PluginRegistry::agentIds() const {
    QStringList ids;
    for (const auto& e : entries_)
        if (e->agent) ids << e->record.id;
    return ids;
}

QStringList PluginRegistry::environmentIds() const {
    QStringList ids;
    for (const auto& e : entries_)
        if (e->environment) ids << e->record.id;
    return ids;
}

QString PluginRegistry::failureOf(const QString& id) const {
    for (const PluginRecord& record : records())
        if (record.id == id && !record.loaded()) return QStringLiteral("%1: %2").arg(record.file, record.reason);
    return QString();
}

AgentPlugin* PluginRegistry::agentPlugin(const QString& id) const {
    for (const auto& e : entries_)
        if (e->agent && e->record.id == id) return e->agent;
    return nullptr;
}

ScriptAgentPlugin* PluginRegistry::scriptAgentPlugin(const QString& id) const {
    for (const auto& e : entries_)
        if (e->script && e->record.id == id) return e->script;
    return nullptr;
}

QString PluginRegistry::scriptAgentPluginFor(const QString& file) const {
    for (const auto& e : entries_)
        if (e->script && e->script->runs(file)) return e->record.id;
    return QString();
}

EnvironmentPlugin* PluginRegistry::environmentPlugin(const QString& id) const {
    for (const auto& e : entries_)
        if (e->environment && e->record.id == id) return e->environment;
    return nullptr;
}

}  // namespace crawlerlab
