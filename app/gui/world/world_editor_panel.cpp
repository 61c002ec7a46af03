// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_editor_panel.h"

#include <QActionGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "app/gui/world/world_document.h"
#include "app/gui/world/world_grid_editor.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui {

namespace {
// The sizes the loaders accept stay well above what a classroom grid needs.
const int kMaximumSide = 32;
}  // namespace

WorldEditorPanel::WorldEditorPanel(WorldDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), grid_(new WorldGridEditor(document, this)) {
    controls_ = new QWidget(this);
    auto* controlsLayout = new QVBoxLayout(controls_);
    controlsLayout->setContentsMargins(0, 0, 0, 0);
    controlsLayout->addWidget(buildBrushes());
    // The world's settings fold away, so the reward grid keeps the dock's height on a small screen.
    settingsToggle_ = new QToolButton(controls_);
    settingsToggle_->setObjectName(QStringLiteral("worldSettingsToggle"));
    settingsToggle_->setText(tr("World: name, size, slip, edges, presets"));
    settingsToggle_->setCheckable(true);
    settingsToggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    settingsToggle_->setArrowType(Qt::RightArrow);
    settingsToggle_->setAutoRaise(true);
    controlsLayout->addWidget(settingsToggle_);
    QWidget* settings = buildSettings();
    settings->setVisible(false);
    controlsLayout->addWidget(settings);
    connect(settingsToggle_, &QToolButton::toggled, this, [this, settings](bool open) {
        settings->setVisible(open);
        settingsToggle_->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
    });
    auto* arrivalRow = new QFormLayout;
    arrivalRow->setContentsMargins(4, 0, 4, 0);
    arrivalRow->addRow(tr("Arrival reward"), arrival_);
    controlsLayout->addLayout(arrivalRow);
    note_ = new QLabel(this);
    note_->setWordWrap(true);
    note_->hide();
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(note_);
    layout->addWidget(controls_);
    layout->addWidget(grid_, 1);
    connect(&document_, &WorldDocument::edited, this, &WorldEditorPanel::showWorld);
    connect(&document_, &WorldDocument::loaded, this, &WorldEditorPanel::showWorld);
    connect(grid_, &WorldGridEditor::selectionChanged, this, &WorldEditorPanel::showSelectedArrival);
    connect(grid_, &WorldGridEditor::refused, this, &WorldEditorPanel::errorOccurred);
    showWorld();
}

QWidget* WorldEditorPanel::buildBrushes() {
    auto* box = new QWidget(this);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    brushes_ = new QActionGroup(this);
    int placed = 0;
    const auto place = [&](QAction* action) {
        auto* button = new QToolButton(box);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        grid->addWidget(button, placed / 3, placed % 3);
        ++placed;
    };
    const auto add = [&](const QString& text, int kind, const QString& help) {
        auto* action = new QAction(text, this);
        action->setCheckable(true);
        action->setData(kind);
        action->setToolTip(help);
        brushes_->addAction(action);
        place(action);
        return action;
    };
    add(tr("Rewards"), -1, tr("Click a triangle to edit the reward of that action"))->setChecked(true);
    add(tr("Free"), int(core::CellKind::Free), tr("Paint free cells"));
    add(tr("Wall"), int(core::CellKind::Wall), tr("Paint walls: no move goes into them"));
    add(tr("Start"), int(core::CellKind::Start), tr("Move the start cell"));
    add(tr("Terminal"), int(core::CellKind::Terminal), tr("Paint terminals: arriving ends the episode"));
    add(tr("Cliff"), int(core::CellKind::Cliff), tr("Paint cliffs: arriving sends the agent back to the start"));
    connect(brushes_, &QActionGroup::triggered, this, [this](QAction* action) {
        const int kind = action->data().toInt();
        grid_->setBrush(kind < 0 ? std::nullopt : std::optional<core::CellKind>(core::CellKind(kind)));
    });
    // The buttons say Undo and Redo only: the stack's own actions read "Undo Name = …", which would widen the
    // dock past a projector's screen with a long edit; the edit is named in the tooltip.
    QUndoStack* stack = document_.undoStack();
    const auto stackAction = [&](const QString& text, bool undo) {
        auto* action = new QAction(text, this);
        action->setEnabled(undo ? stack->canUndo() : stack->canRedo());
        connect(stack, undo ? &QUndoStack::canUndoChanged : &QUndoStack::canRedoChanged, action, &QAction::setEnabled);
        connect(stack, undo ? &QUndoStack::undoTextChanged : &QUndoStack::redoTextChanged, action,
                [action, text](const QString& edit) {
                    action->setToolTip(edit.isEmpty() ? text : tr("%1: %2").arg(text, edit));
                });
        connect(action, &QAction::triggered, stack, undo ? &QUndoStack::undo : &QUndoStack::redo);
        return action;
    };
    place(stackAction(tr("Undo"), true));
    place(stackAction(tr("Redo"), false));
    return box;
}

QWidget* WorldEditorPanel::buildSettings() {
    auto* box = new QWidget(this);
    auto* form = new QFormLayout(box);
    form->setContentsMargins(4, 0, 4, 0);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    name_ = new QLineEdit(box);
    name_->setObjectName(QStringLiteral("worldName"));
    name_->setToolTip(tr("The world's name: the window's title and a saved file show it"));
    description_ = new QLineEdit(box);
    description_->setObjectName(QStringLiteral("worldDescription"));
    description_->setToolTip(tr("What the world is and where it comes from, saved in its file"));
    rows_ = new QSpinBox(box);
    cols_ = new QSpinBox(box);
    rows_->setRange(1, kMaximumSide);
    cols_->setRange(1, kMaximumSide);
    // Resized once the size is typed (Enter or leaving the box), not at every digit: "12" is no 1 then 12.
    rows_->setKeyboardTracking(false);
    cols_->setKeyboardTracking(false);
    auto* size = new QWidget(box);
    auto* sizeLayout = new QHBoxLayout(size);
    sizeLayout->setContentsMargins(0, 0, 0, 0);
    sizeLayout->addWidget(rows_);
    sizeLayout->addWidget(new QLabel(tr("x"), size));
    sizeLayout->addWidget(cols_);
    slip_ = new QDoubleSpinBox(box);
    slip_->setRange(0, 1);
    slip_->setSingleStep(0.05);
    slip_->setToolTip(tr("Probability that a move goes sideways instead"));
    edges_ = new QComboBox(box);
    edges_->addItem(tr("Block (not an action)"), int(core::EdgeRule::Block));
    edges_->addItem(tr("Bounce (stay in place)"), int(core::EdgeRule::Bounce));
    arrival_ = new QDoubleSpinBox(this);
    arrival_->setRange(-1e6, 1e6);
    arrival_->setDecimals(3);
    arrival_->setToolTip(tr("Paid on arriving in the selected cell, on top of the move's reward"));
    presets_ = new QComboBox(box);
    // No preset is pre-selected: the combo would otherwise name one that is not the world being edited.
    presets_->setPlaceholderText(tr("Choose a preset"));
    presets_->addItems(presetNames());
    presets_->setCurrentIndex(-1);
    auto* loadPreset = new QPushButton(tr("Load preset"), box);
    auto* presetRow = new QWidget(box);
    auto* presetLayout = new QHBoxLayout(presetRow);
    presetLayout->setContentsMargins(0, 0, 0, 0);
    presetLayout->addWidget(presets_, 1);
    presetLayout->addWidget(loadPreset);
    form->addRow(tr("Name"), name_);
    form->addRow(tr("Description"), description_);
    form->addRow(tr("Size (rows x cols)"), size);
    form->addRow(tr("Slip"), slip_);
    form->addRow(tr("Edges"), edges_);
    form->addRow(tr("Preset"), presetRow);

    const auto resize = [this] {
        if (!updating_) document_.resize(rows_->value(), cols_->value());
    };
    connect(rows_, &QSpinBox::valueChanged, this, resize);
    connect(cols_, &QSpinBox::valueChanged, this, resize);
    connect(slip_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!updating_) document_.setSlip(v);
    });
    connect(edges_, &QComboBox::activated, this,
            [this](int index) { document_.setEdges(core::EdgeRule(edges_->itemData(index).toInt())); });
    connect(arrival_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!updating_) document_.setArrivalReward(grid_->selectedRow(), grid_->selectedCol(), v);
    });
    connect(name_, &QLineEdit::editingFinished, this, [this] {
        if (!updating_ && name_->text() != document_.world().name) document_.setName(name_->text());
    });
    connect(description_, &QLineEdit::editingFinished, this, [this] {
        if (!updating_ && description_->text() != document_.world().description)
            document_.setDescription(description_->text());
    });
    connect(loadPreset, &QPushButton::clicked, this, [this] {
        QString error;
        if (!document_.loadPreset(presets_->currentText(), &error)) emit errorOccurred(error);
    });
    return box;
}

void WorldEditorPanel::showWorld() {
    const World& w = document_.world();
    updating_ = true;
    rows_->setValue(w.rows);
    cols_->setValue(w.cols);
    slip_->setValue(w.slip);
    edges_->setCurrentIndex(edges_->findData(int(w.edges)));
    if (!name_->hasFocus()) name_->setText(w.name);
    if (!description_->hasFocus()) description_->setText(w.description);
    description_->setCursorPosition(0);
    updating_ = false;
    showSelectedArrival();
    grid_->update();
}

void WorldEditorPanel::showSelectedArrival() {
    const World& w = document_.world();
    const core::StateId s = w.stateAt(grid_->selectedRow(), grid_->selectedCol());
    updating_ = true;
    arrival_->setValue(!w.arrive.empty() && s < w.stateCount() ? w.arrive[s] : 0);
    updating_ = false;
}

void WorldEditorPanel::setEditable(bool editable, const QString& reason) {
    editable_ = editable;
    // Read-only, the brushes and the world's settings would only be greyed: hidden, the table gets their room
    // (a projector's dock shows the kinematic crawler's whole table, numbers readable).
    controls_->setVisible(editable);
    grid_->setEnabled(editable);
    note_->setText(reason);
    note_->setVisible(!editable && !reason.isEmpty());
}

}  // namespace crawlerlab::gui
