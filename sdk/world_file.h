// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// World files (*.world.json, format version 1, docs/world-format.md) and the
// shipped presets, addressable as "preset:NAME" wherever a world is taken.
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <optional>

#include "sdk/world.h"

namespace crawlerlab {

/**
 * Parses a world file's text. On failure returns nothing and sets `error`
 * to one line naming `source`, the key (with the row and column of the bad
 * value, e.g. "rewards.up[2][3]") and what was expected.
 */
CRAWLERLAB_SDK_EXPORT std::optional<World> parseWorld(const QByteArray& json, const QString& source, QString* error);

/** Loads a world from a file path, from "preset:NAME" or from standard input ("-", named "stdin" in errors). */
CRAWLERLAB_SDK_EXPORT std::optional<World> loadWorld(const QString& pathOrPreset, QString* error);

/** The world as format-v1 JSON; parseWorld() of it gives an equal World. */
CRAWLERLAB_SDK_EXPORT QByteArray worldToJson(const World& world);

/**
 * Writes the world atomically (QSaveFile: the old file stays intact unless
 * the new one was written completely). Returns false and sets `error` on failure.
 */
CRAWLERLAB_SDK_EXPORT bool saveWorld(const World& world, const QString& path, QString* error);

/** The names of the shipped presets ("flat", "rough", "sutton-3.5", ...). */
CRAWLERLAB_SDK_EXPORT QStringList presetNames();

}  // namespace crawlerlab
