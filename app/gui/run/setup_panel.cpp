// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/setup_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSpinBox>
#include <QVBoxLayout>
#include <limits>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/script_chooser.h"
#include "app/gui/world/world_chooser.h"
#include "sdk/plugin/registry.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui {

namespace {
const QString kWorldKey = QStringLiteral("world");
}  // namespace

SetupPanel::SetupPanel(const PluginRegistry& registry, QWidget* parent) : QWidget(parent), registry_(registry) {
    auto* layout = new QVBoxLayout(this);
    auto* environmentGroup = new QGroupBox(tr("Environment"), this);
    auto* environmentLayout = new QFormLayout(environmentGroup);
    environmentBox_ = new QComboBox(environmentGroup);
    environmentBox_->setObjectName(QStringLiteral("environmentBox"));
    for (const QString& id : registry_.environmentIds())
        environmentBox_->addItem(registry_.environmentPlugin(id)->name(), id);
    worldChooser_ = new WorldChooser(environmentGroup);
    environmentEditor_ = new ParameterEditor(environmentGroup);
    environmentLayout->addRow(tr("Kind"), environmentBox_);
    environmentLayout->addRow(tr("World"), worldChooser_);
    environmentLayout->addRow(environmentEditor_);

    auto* agentGroup = new QGroupBox(tr("Algorithm"), this);
    auto* agentLayout = new QFormLayout(agentGroup);
    algorithmBox_ = new QComboBox(agentGroup);
    algorithmBox_->setObjectName(QStringLiteral("algorithmBox"));
    for (const QString& id : registry_.agentIds()) algorithmBox_->addItem(registry_.agentPlugin(id)->name(), id);
    agentEditor_ = new ParameterEditor(agentGroup);
    scriptChooser_ = new ScriptChooser(agentGroup);
    seed_ = new QSpinBox(agentGroup);
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setValue(1);
    seed_->setToolTip(
        tr("Seed of the agent's and the world's random numbers; applies at the next Reset, "
           "and the same seed repeats the same run"));
    // Long plugin names must not squeeze the labels: the boxes may be narrower than their longest item.
    for (QComboBox* box : {environmentBox_, algorithmBox_}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(12);
    }
    agentLayout->addRow(tr("Algorithm"), algorithmBox_);
    agentLayout->addRow(tr("File"), scriptChooser_);
    scriptLabel_ = agentLayout->labelForField(scriptChooser_);
    agentLayout->addRow(agentEditor_);
    agentLayout->addRow(tr("Seed"), seed_);
    layout->addWidget(environmentGroup);
    layout->addWidget(agentGroup);
    layout->addStretch(1);
    setMinimumWidth(340);
    setMaximumWidth(420);

    connect(environmentBox_, &QComboBox::activated, this,
            [this](int index) { emit environmentChosen(environmentBox_->itemData(index).toString()); });
    connect(algorithmBox_, &QComboBox::activated, this,
            [this](int index) { emit algorithmChosen(algorithmBox_->itemData(index).toString()); });
    connect(worldChooser_, &WorldChooser::worldRequested, this, &SetupPanel::worldRequested);
    connect(scriptChooser_, &ScriptChooser::fileChosen, this, &SetupPanel::scriptChosen);
    connect(scriptChooser_, &ScriptChooser::reloadRequested, this, &SetupPanel::scriptReloadRequested);
    connect(agentEditor_, &ParameterEditor::valueChanged, this, &SetupPanel::agentParameterChanged);
    connect(environmentEditor_, &ParameterEditor::valueChanged, this, &SetupPanel::environmentParametersChanged);
}

void SetupPanel::showChoice(const SessionChoice& choice, const ParameterDescriptions& agentDescriptions) {
    environmentBox_->setCurrentIndex(environmentBox_->findData(choice.environmentId));
    algorithmBox_->setCurrentIndex(algorithmBox_->findData(choice.agentId));
    QSignalBlocker quietEnvironment(environmentEditor_), quietAgent(agentEditor_);
    if (EnvironmentPlugin* plugin = registry_.environmentPlugin(choice.environmentId)) {
        const ParameterDescriptions descriptions = plugin->parameters();
        bool hasWorld = false;
        for (const ParameterDescription& d : descriptions) hasWorld = hasWorld || d.key == kWorldKey;
        worldChooser_->setEnabled(hasWorld);
        if (hasWorld) worldChooser_->setCurrentSource(choice.environmentParameters.value(kWorldKey).toString());
        environmentEditor_->setDescriptions(descriptions, choice.environmentParameters, {kWorldKey});
    }
    const bool script = registry_.scriptAgentPlugin(choice.agentId) != nullptr;
    scriptChooser_->setVisible(script);
    scriptLabel_->setVisible(script);
    const QString fileKey = QLatin1String(scriptFileKey());
    scriptChooser_->setFile(script ? choice.agentParameters.value(fileKey).toString() : QString());
    if (registry_.agentPlugin(choice.agentId)) {
        // A script's file has its own row above the editor.
        agentEditor_->setDescriptions(agentDescriptions, choice.agentParameters, script ? QStringList{fileKey} : QStringList{});
        if (QWidget* gamma = agentEditor_->editorFor(QStringLiteral("gamma")))
            gamma->setToolTip(gamma->toolTip() + tr("\nThe window starts with γ = 0.95: on the flat surface the "
                                                    "paper's γ = 0.9 learns a slower 8-step gait (0.375 per step)."));
    }
}

}  // namespace crawlerlab::gui
