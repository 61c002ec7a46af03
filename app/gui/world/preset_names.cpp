// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/preset_names.h"

#include <QCoreApplication>

namespace crawlerlab::gui {

namespace {
// The names as the preset files spell them, for lupdate (a test checks that every preset's name is here).
const char* const kPresetNames[] = {
    QT_TRANSLATE_NOOP("PresetNames", "4x3 world"),
    QT_TRANSLATE_NOOP("PresetNames", "Cliff walking"),
    QT_TRANSLATE_NOOP("PresetNames", "Flat surface"),
    QT_TRANSLATE_NOOP("PresetNames", "FrozenLake 4x4"),
    QT_TRANSLATE_NOOP("PresetNames", "FrozenLake 8x8"),
    QT_TRANSLATE_NOOP("PresetNames", "Rough surface (deep snow)"),
    QT_TRANSLATE_NOOP("PresetNames", "Gridworld with A and B"),
    QT_TRANSLATE_NOOP("PresetNames", "Small gridworld"),
    QT_TRANSLATE_NOOP("PresetNames", "Windy gridworld"),
};
}  // namespace

QString presetNameInLanguage(const QString& name) {
    for (const char* preset : kPresetNames)
        if (name == QLatin1String(preset)) return QCoreApplication::translate("PresetNames", preset);
    return name;
}

}  // namespace crawlerlab::gui
