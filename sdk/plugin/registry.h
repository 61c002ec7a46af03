// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Finds, checks and loads the agent and environment plugins. A broken plugin
// never takes the others down: it is listed with the reason it failed, and
// every check that can be made from the metadata is made before any of the
// plugin's code runs.
#include <QList>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "sdk/plugin/agent.h"
#include "sdk/plugin/environment.h"
#include "sdk/sdk_export.h"

class QPluginLoader;

namespace crawlerlab {

class ScriptAgentPlugin;

/** What the registry found in one file; what `crawlerlab-cli plugins` prints. */
struct CRAWLERLAB_SDK_EXPORT PluginRecord {
    QString id;    ///< from plugin.json; empty when the metadata had none
    QString kind;  ///< "agent" or "environment"
    QString name;
    QString version;  ///< the plugin's own version
    QString file;     ///< absolute path
    QString status;   ///< "loaded" or "failed"
    QString reason;   ///< why it failed; empty when loaded

    bool loaded() const { return status == QLatin1String("loaded"); }
};

class CRAWLERLAB_SDK_EXPORT PluginRegistry {
public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    /**
     * The folders searched by default, in order: the executable's folder, its
     * `plugins/` subfolder and the installed plugin folder (`../lib/crawlerlab/plugins`), the installed
     * plugin folder beside this SDK library (`crawlerlab/plugins` next to libcrawlerlab-sdk.so, for a
     * program without an application object, e.g. Python), the user's plugin folder
     * (`$XDG_DATA_HOME/crawlerlab/plugins`, `~/.local/share/crawlerlab/plugins`: the same for every program),
     * then every entry of the ':'-separated CRAWLERLAB_PLUGIN_PATH. Folders that do not exist
     * are kept; scan() skips them.
     */
    static QStringList defaultSearchPaths();

    /** Replaces the folders scan() looks in (defaultSearchPaths() until set). */
    void setSearchPaths(const QStringList& folders);
    QStringList searchPaths() const;

    /**
     * Looks at every shared library in the search folders (not recursively),
     * in folder order and by file name within a folder. Plugins loaded by an
     * earlier scan stay loaded; their records are kept. When two plugins have
     * the same id the first one found wins.
     */
    void scan();

    /**
     * Inspects one plugin file outside the search folders (`--algorithm
     * PLUGIN-FILE`); returns its record (failed with the reason when it is no
     * plugin). A file already seen is not loaded twice.
     */
    PluginRecord scanFile(const QString& file);

    /** Every file looked at, loaded or failed, in the order found. */
    QList<PluginRecord> records() const;
    /** The record of `file` (absolute path), or null. */
    const PluginRecord* recordForFile(const QString& file) const;

    /** Why a plugin with `id` did not load ("FILE: reason"), or empty when no plugin of that id failed. */
    QString failureOf(const QString& id) const;

    QStringList agentIds() const;
    QStringList environmentIds() const;
    /** The loaded plugin with `id`, or null. Owned by the registry; valid while it lives. */
    AgentPlugin* agentPlugin(const QString& id) const;
    EnvironmentPlugin* environmentPlugin(const QString& id) const;
    /** The script interface of the loaded agent plugin `id` (sdk/plugin/script_agent.h), or null. */
    ScriptAgentPlugin* scriptAgentPlugin(const QString& id) const;
    /** The id of the loaded agent plugin that runs the script `file` (e.g. "python" for a .py), or empty. */
    QString scriptAgentPluginFor(const QString& file) const;

private:
    struct Entry;
    void inspect(const QString& file);
    bool idTaken(const QString& id) const;

    QStringList searchPaths_;
    std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace crawlerlab
