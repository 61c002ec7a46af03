// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The bundled presets' names (worlds/*.world.json, written in English) in the window's language, for the title
// bar and the captions. The files keep their English names: a saved copy is the same world in every language.
#include <QString>

namespace crawlerlab::gui {

/** `name` in the window's language when it is a bundled preset's name ("Flat surface" is "Flache Oberfläche"). */
QString presetNameInLanguage(const QString& name);

}  // namespace crawlerlab::gui
