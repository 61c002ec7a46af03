// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_chooser.h"

#include <QFileDialog>
#include <QFileInfo>

#include "sdk/world_file.h"

namespace crawlerlab::gui {

namespace {
// The item that opens the file dialog has no source of its own.
const QString kOpenFileItem;
}  // namespace

WorldChooser::WorldChooser(QWidget* parent) : QComboBox(parent) {
    for (const QString& name : presetNames()) addItem(name, QStringLiteral("preset:") + name);
    insertSeparator(count());
    addItem(tr("Open world file…"), kOpenFileItem);
    setToolTip(
        tr("The grid world: a preset (flat and rough are the paper's crawler surfaces) or a world file "
           "(*.world.json)"));
    setPlaceholderText(tr("none: this kind computes its world"));
    connect(this, &QComboBox::activated, this, &WorldChooser::onActivated);
}

int WorldChooser::indexOfSource(const QString& source) const {
    for (int i = 0; i < count(); ++i)
        if (!source.isEmpty() && itemData(i).toString() == source) return i;
    return -1;
}

void WorldChooser::setEdited(bool edited) {
    showItemUnedited();
    if (!edited || currentIndex() < 0) return;
    editedIndex_ = currentIndex();
    editedItemText_ = itemText(editedIndex_);
    setItemText(editedIndex_, tr("%1 (edited)").arg(editedItemText_));
}

void WorldChooser::showItemUnedited() {
    if (editedIndex_ >= 0 && editedIndex_ < count()) setItemText(editedIndex_, editedItemText_);
    editedIndex_ = -1;
}

void WorldChooser::setCurrentSource(const QString& given) {
    if (given.isEmpty()) return;
    // The reward-table crawler names its tables "flat" and "rough": the presets of those names.
    const QString source = presetNames().contains(given) ? QStringLiteral("preset:") + given : given;
    // The same world shown again (the setup redrawn) is still the edited one.
    const bool stillEdited = editedIndex_ >= 0 && source == current_;
    showItemUnedited();
    int index = indexOfSource(source);
    if (index < 0) {
        // Opened files go just above "Open world file…", so the presets keep their places.
        index = count() - 1;
        insertItem(index, QFileInfo(source).fileName(), source);
        setItemData(index, source, Qt::ToolTipRole);
    }
    current_ = source;
    QSignalBlocker quiet(this);
    setCurrentIndex(index);
    if (stillEdited) setEdited(true);
}

void WorldChooser::showNoWorld() {
    showItemUnedited();
    current_.clear();
    QSignalBlocker quiet(this);
    setCurrentIndex(-1);
}

void WorldChooser::onActivated(int index) {
    QString source = itemData(index).toString();
    if (source.isEmpty()) {
        source = QFileDialog::getOpenFileName(this, tr("Open world file"), QString(),
                                              tr("World files (*.world.json *.json);;All files (*)"));
    }
    // Until the window has loaded the world, the chooser keeps showing the one in use.
    if (current_.isEmpty())
        showNoWorld();
    else
        setCurrentSource(current_);
    if (!source.isEmpty() && source != current_) emit worldRequested(source);
}

}  // namespace crawlerlab::gui
