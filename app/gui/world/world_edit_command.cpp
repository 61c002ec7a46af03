// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_edit_command.h"

#include "app/gui/world/world_document.h"

namespace crawlerlab::gui {

WorldEditCommand::WorldEditCommand(WorldDocument& document, World before, World after, const QString& text)
    : QUndoCommand(text), document_(document), before_(std::move(before)), after_(std::move(after)) {}

void WorldEditCommand::undo() {
    document_.apply(before_);
}

void WorldEditCommand::redo() {
    document_.apply(after_);
}

}  // namespace crawlerlab::gui
