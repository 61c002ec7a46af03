// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Nothing may crash on any input: every prefix of a preset, and presets with
// bytes replaced, are parsed; each must give a world or a one-line error.
#include <QFile>

#include "world_test_support.h"

namespace crawlerlab {
namespace {

QByteArray presetText(const char* name) {
    QFile f(QStringLiteral(":/crawlerlab/worlds/") + QLatin1String(name) + QStringLiteral(".world.json"));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
    return f.readAll();
}

void expectWorldOrOneLineError(const QByteArray& text) {
    QString error;
    const std::optional<World> w = parseWorld(text, QStringLiteral("fuzz"), &error);
    if (w) {
        EXPECT_TRUE(error.isEmpty());
        EXPECT_EQ(core::validateWorld(w->view()), core::WorldError::None);
    } else {
        EXPECT_TRUE(error.startsWith(QLatin1String("fuzz: "))) << error.toStdString();
        EXPECT_FALSE(error.contains(QLatin1Char('\n'))) << error.toStdString();
    }
}

TEST(WorldFileRobustness, EveryTruncationOfAPresetIsRefusedCleanly) {
    for (const char* name : {"aima-4x3", "sutton-3.5", "windy"}) {
        const QByteArray text = presetText(name);
        for (int n = 0; n < text.size() - 2; ++n) {
            QString error;
            EXPECT_FALSE(parseWorld(text.left(n), QStringLiteral("cut"), &error).has_value()) << name << " at " << n;
            EXPECT_FALSE(error.isEmpty());
        }
    }
}

TEST(WorldFileRobustness, PresetsWithBytesReplacedNeverCrash) {
    // A fixed linear congruential sequence: the same cases on every run.
    uint32_t seed = 12345;
    auto next = [&seed]() { return seed = seed * 1664525u + 1013904223u; };
    const char replacements[] = "0123456789-.eE\"[]{},:#STCX \n\\";
    for (const char* name : {"flat", "cliff", "aima-4x3", "sutton-3.5", "windy"}) {
        const QByteArray text = presetText(name);
        for (int round = 0; round < 400; ++round) {
            QByteArray mutated = text;
            for (int k = 0; k < 3; ++k)
                mutated[static_cast<int>(next() % static_cast<uint32_t>(mutated.size()))] =
                    replacements[next() % (sizeof(replacements) - 1)];
            expectWorldOrOneLineError(mutated);
        }
    }
}

TEST(WorldFileRobustness, ControlCharactersInAKeyDoNotBreakTheErrorLine) {
    QString error;
    EXPECT_FALSE(
        parseWorld("{\"format\": \"crawlerlab.world\", \"version\": 1, \"ro\\nws\": 1}", QStringLiteral("x"), &error));
    EXPECT_EQ(error.toStdString(),
              "x: ro?ws: unknown key (expected one of format, version, name, description, rows, "
              "cols, map, edges, slip, rewards, arrive, jumps, wind)");
}

TEST(WorldFileRobustness, WrongTypesEverywhereAreRefused) {
    const char* const bodies[] = {"\"map\": 3",
                                  "\"map\": [1]",
                                  "\"rewards\": []",
                                  "\"rewards\": {\"up\": 1}",
                                  "\"rewards\": {\"up\": [1]}",
                                  "\"arrive\": {}",
                                  "\"jumps\": {}",
                                  "\"jumps\": [1]",
                                  "\"jumps\": [{\"from\": [0]}]",
                                  "\"jumps\": [{\"to\": [0, 0]}]",
                                  "\"wind\": 1",
                                  "\"wind\": [0.5]",
                                  "\"name\": 1",
                                  "\"description\": []",
                                  "\"slip\": \"0\"",
                                  "\"edges\": null"};
    for (const char* body : bodies) {
        const QByteArray text =
            QByteArray("{\"format\": \"crawlerlab.world\", \"version\": 1, \"rows\": 1, \"cols\": 1, ") + body + "}";
        QString error;
        EXPECT_FALSE(parseWorld(text, QStringLiteral("t"), &error).has_value()) << body;
        EXPECT_TRUE(error.startsWith(QLatin1String("t: "))) << error.toStdString();
    }
}

}  // namespace
}  // namespace crawlerlab
