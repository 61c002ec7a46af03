// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/setup_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QScrollBar>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/script_chooser.h"
#include "app/gui/run/table_source_note.h"
#include "app/gui/world/world_chooser.h"
#include "sdk/plugin/registry.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui {

namespace {
QFormLayout* narrowForm(QWidget* parent) {
    auto* form = new QFormLayout(parent);
    // A field goes under its label when both do not fit side by side: the panel stays narrow in any language.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    return form;
}
}  // namespace

SetupPanel::SetupPanel(const PluginRegistry& registry, QWidget* parent) : QScrollArea(parent), registry_(registry) {
    setObjectName(QStringLiteral("setupPanel"));
    auto* content = new QWidget(this);
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    tableSource_ = new TableSourceNote(content);
    layout->addWidget(tableSource_);
    auto* environmentGroup = new QGroupBox(tr("Environment"), content);
    auto* environmentLayout = narrowForm(environmentGroup);
    environmentBox_ = new QComboBox(environmentGroup);
    environmentBox_->setObjectName(QStringLiteral("environmentBox"));
    for (const QString& id : registry_.environmentIds())
        environmentBox_->addItem(registry_.environmentPlugin(id)->name(), id);
    worldChooser_ = new WorldChooser(environmentGroup);
    worldChooser_->setObjectName(QStringLiteral("worldChooser"));
    environmentEditor_ = new ParameterEditor(environmentGroup);
    environmentLayout->addRow(tr("Kind"), environmentBox_);
    environmentLayout->addRow(tr("World"), worldChooser_);
    environmentLayout->addRow(environmentEditor_);

    auto* agentGroup = new QGroupBox(tr("Algorithm"), content);
    auto* agentLayout = narrowForm(agentGroup);
    algorithmBox_ = new QComboBox(agentGroup);
    algorithmBox_->setObjectName(QStringLiteral("algorithmBox"));
    for (const QString& id : registry_.agentIds()) algorithmBox_->addItem(registry_.agentPlugin(id)->name(), id);
    agentEditor_ = new ParameterEditor(agentGroup);
    scriptChooser_ = new ScriptChooser(agentGroup);
    seed_ = new QSpinBox(agentGroup);
    seed_->setObjectName(QStringLiteral("seedBox"));
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setValue(1);
    seed_->setKeyboardTracking(false);  // a seed of 150 starts one run over, not three (1, 15, 150)
    seed_->setToolTip(
        tr("Seed of the agent's and the world's random numbers; applies at the next Reset, "
           "and the same seed repeats the same run"));
    agentLayout->addRow(tr("Algorithm"), algorithmBox_);
    agentLayout->addRow(tr("File"), scriptChooser_);
    scriptLabel_ = agentLayout->labelForField(scriptChooser_);
    agentLayout->addRow(agentEditor_);
    agentLayout->addRow(tr("Seed"), seed_);
    layout->addWidget(environmentGroup);
    layout->addWidget(agentGroup);
    layout->addStretch(1);
    setWidget(content);
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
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

QSize SetupPanel::minimumSizeHint() const {
    const QSize inner = widget() ? widget()->minimumSizeHint() : QSize();
    const int bar = verticalScrollBar()->sizeHint().width();
    return QSize(inner.width() + bar + 2 * frameWidth(), 120);
}

QSize SetupPanel::sizeHint() const {
    return QSize(minimumSizeHint().width() + 24, widget() ? widget()->sizeHint().height() : 400);
}

QString SetupPanel::worldKeyOf(const ParameterDescriptions& descriptions) {
    for (const QString& key : {QStringLiteral("world"), QStringLiteral("table")})
        for (const ParameterDescription& d : descriptions)
            if (d.key == key) return key;
    return {};
}

void SetupPanel::showChoice(const SessionChoice& choice, const ParameterDescriptions& agentDescriptions) {
    environmentBox_->setCurrentIndex(environmentBox_->findData(choice.environmentId));
    algorithmBox_->setCurrentIndex(algorithmBox_->findData(choice.agentId));
    QSignalBlocker quietEnvironment(environmentEditor_), quietAgent(agentEditor_);
    if (EnvironmentPlugin* plugin = registry_.environmentPlugin(choice.environmentId)) {
        const ParameterDescriptions descriptions = plugin->parameters();
        const QString worldKey = worldKeyOf(descriptions);
        worldChooser_->setEnabled(!worldKey.isEmpty());
        // The world that learns: the choice's, else the plugin's default (a kind chosen anew starts on it).
        ParameterSet shown = defaultParameters(descriptions);
        for (auto it = choice.environmentParameters.begin(); it != choice.environmentParameters.end(); ++it)
            shown[it.key()] = it.value();
        if (worldKey.isEmpty())
            worldChooser_->showNoWorld();
        else
            worldChooser_->setCurrentSource(shown.value(worldKey).toString());
        environmentEditor_->setDescriptions(descriptions, choice.environmentParameters, {worldKey});
    }
    const bool script = registry_.scriptAgentPlugin(choice.agentId) != nullptr;
    scriptChooser_->setVisible(script);
    scriptLabel_->setVisible(script);
    const QString fileKey = QLatin1String(scriptFileKey());
    scriptChooser_->setFile(script ? choice.agentParameters.value(fileKey).toString() : QString());
    if (registry_.agentPlugin(choice.agentId)) {
        // A script's file has its own row above the editor.
        agentEditor_->setDescriptions(agentDescriptions, choice.agentParameters,
                                      script ? QStringList{fileKey} : QStringList{});
        if (QWidget* gamma = agentEditor_->editorFor(QStringLiteral("gamma")))
            gamma->setToolTip(gamma->toolTip() + tr("\nThe window starts with γ = 0.95: on the flat surface the "
                                                    "paper's γ = 0.9 learns a slower 8-step gait (0.375 per step)."));
    }
}

}  // namespace crawlerlab::gui
