// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The world the reward editor edits: a World, the file it came from and an
// undo stack on which every edit is one command. The stack's clean state is
// "saved", so undoing back to the saved world clears the window's `*`.
#include <QObject>
#include <QUndoStack>

#include "sdk/world.h"

namespace crawlerlab::gui {

class WorldDocument : public QObject {
    Q_OBJECT

public:
    explicit WorldDocument(QObject* parent = nullptr);
    /** Without a last modifiedChanged(): being destroyed is not a change a listener should act on. */
    ~WorldDocument() override;

    const World& world() const { return world_; }
    /** The world file this world was loaded from or saved to; empty for a preset or a new world. */
    QString path() const { return path_; }
    bool isModified() const { return !stack_.isClean(); }
    QUndoStack* undoStack() { return &stack_; }

    /** Starts over on `world` (loaded, not edited): clears the undo history; emits loaded(). */
    void load(const World& world, const QString& path);

    /** Pushes an edit that turns the world into `after`, named `text` in the Edit menu; nothing if equal. */
    void edit(const World& after, const QString& text);

    void setReward(int row, int col, int action, double value);
    void setCellKind(int row, int col, core::CellKind kind);
    void setArrivalReward(int row, int col, double value);
    void resize(int rows, int cols);
    void setSlip(double slip);
    /** The world's name and description, as the title, the chooser and a saved file show them. */
    void setName(const QString& name);
    void setDescription(const QString& description);
    void setEdges(core::EdgeRule edges);
    /** Loads the preset's world into the editor as one undoable edit. */
    bool loadPreset(const QString& name, QString* error);

    /** Writes the world atomically (sdk's saveWorld) and marks it saved. */
    bool save(const QString& path, QString* error);

    /** Applied by the undo commands only. */
    void apply(const World& world);

signals:
    /** The world changed by an edit, an undo or a redo. `structural`: more than rewards changed. */
    void edited(const World& world, bool structural);
    /** A new world was loaded (not an edit). */
    void loaded(const World& world);
    void modifiedChanged(bool modified);

private:
    World world_;
    QString path_;
    QUndoStack stack_;
};

/** "free", "wall", "start", "terminal", "cliff", translated. */
QString cellKindLabel(core::CellKind kind);

/** Whether `a` and `b` differ in more than their rewards: size, cells, start, slip, edges, jumps, wind. */
bool differsInStructure(const World& a, const World& b);

/** `world` at `rows` x `cols`: kept cells stay where they are, new cells are free with zero rewards. */
World resizedWorld(const World& world, int rows, int cols);

}  // namespace crawlerlab::gui
