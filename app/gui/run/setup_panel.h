// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The window's left panel: what a run is made of. The environment plugin, its world and its parameters; the
// algorithm plugin, its parameters and the seed. It shows a choice and tells what the user changed; starting
// the run is the window's part. It scrolls when the window is too low for all its settings, and its forms put
// a field under its label when the panel is too narrow for both, so nothing in it is ever cut.
#include <QScrollArea>
#include <cstdint>

#include "app/gui/session/session_choice.h"

class QComboBox;
class QSpinBox;

namespace crawlerlab {
class PluginRegistry;
}

namespace crawlerlab::gui {

class ParameterEditor;
class ScriptChooser;
class TableSourceNote;
class WorldChooser;

class SetupPanel : public QScrollArea {
    Q_OBJECT

public:
    /** The environments and algorithms `registry` has loaded, by name. */
    explicit SetupPanel(const PluginRegistry& registry, QWidget* parent = nullptr);

    QComboBox* environmentBox() const { return environmentBox_; }
    QComboBox* algorithmBox() const { return algorithmBox_; }
    WorldChooser* worldChooser() const { return worldChooser_; }
    ParameterEditor* environmentEditor() const { return environmentEditor_; }
    ParameterEditor* agentEditor() const { return agentEditor_; }
    /** The script row of an algorithm that runs one (the python plugin); hidden for the others. */
    ScriptChooser* scriptChooser() const { return scriptChooser_; }
    /** Over the settings while the value table shows tables from elsewhere (the robot's). */
    TableSourceNote* tableSourceNote() const { return tableSource_; }
    /** The seed the next Reset applies. */
    QSpinBox* seedBox() const { return seed_; }

    /**
     * Shows `choice`: its plugins, their parameters (with their defaults where the choice has none) and its
     * world, which is what the run learns on; `agentDescriptions` are the algorithm's parameters (for a script,
     * those the script describes). Emits nothing.
     */
    void showChoice(const SessionChoice& choice, const ParameterDescriptions& agentDescriptions);

    /** The environment parameter the World box edits: "world" (grid world), "table" (reward-table crawler) or none. */
    static QString worldKeyOf(const ParameterDescriptions& descriptions);

    /** As wide as the widest setting, plus the scroll bar: the panel never cuts a label or a field. */
    QSize minimumSizeHint() const override;
    /** A little wider than the minimum: the table gets the rest of the window. */
    QSize sizeHint() const override;

signals:
    void environmentChosen(const QString& environmentId);
    void algorithmChosen(const QString& agentId);
    /** A script for the algorithm was chosen (Choose…), or the one in use should be read again (Reload). */
    void scriptChosen(const QString& file);
    void scriptReloadRequested();
    void worldRequested(const QString& source);
    void agentParameterChanged(const QString& key, const QVariant& value);
    void environmentParametersChanged();

private:
    const PluginRegistry& registry_;
    QComboBox* environmentBox_;
    QComboBox* algorithmBox_;
    WorldChooser* worldChooser_;
    ParameterEditor* environmentEditor_;
    ParameterEditor* agentEditor_;
    ScriptChooser* scriptChooser_;
    QWidget* scriptLabel_;
    QSpinBox* seed_;
    TableSourceNote* tableSource_;
};

}  // namespace crawlerlab::gui
