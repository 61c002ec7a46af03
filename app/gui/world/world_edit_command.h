// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// One edit of the reward editor as an undo command: the world before and
// after. Whole worlds rather than deltas: a 5x5 world is a few hundred bytes,
// and undo then restores exactly what was there, whatever the edit was.
#include <QUndoCommand>

#include "sdk/world.h"

namespace crawlerlab::gui {

class WorldDocument;

class WorldEditCommand : public QUndoCommand {
public:
    WorldEditCommand(WorldDocument& document, World before, World after, const QString& text);

    void undo() override;
    void redo() override;

private:
    WorldDocument& document_;
    World before_;
    World after_;
};

}  // namespace crawlerlab::gui
