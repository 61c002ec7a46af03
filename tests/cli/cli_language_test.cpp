// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab-cli's language: --language, else the system's (LANGUAGE, LC_ALL, LANG), else English.
#include <gtest/gtest.h>

#include "cli_runner.h"

using crawlerlab::testing::runCli;

namespace {
// The language variables all set, so the test does not depend on the machine's own.
QStringList locale(const QString& lang, const QString& language = QString()) {
    return {QStringLiteral("LC_ALL="), QStringLiteral("LC_MESSAGES="), QStringLiteral("LANG=") + lang,
            QStringLiteral("LANGUAGE=") + language};
}
}  // namespace

TEST(CliLanguage, GermanHelpWithTheOptionAnywhere) {
    for (const QStringList& args :
         {QStringList{"--language", "de", "--help"}, QStringList{"--help", "--language=de"}}) {
        const auto r = runCli(args, locale("C.UTF-8"));
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
        EXPECT_TRUE(r.out.startsWith("Aufruf:\n")) << r.out.toStdString();
        EXPECT_TRUE(r.out.contains("wählt die Sprache")) << r.out.toStdString();
    }
}

TEST(CliLanguage, FollowsTheSystemLanguageAndFallsBackToEnglish) {
    EXPECT_TRUE(runCli({"--help"}, locale("de_DE.UTF-8")).out.startsWith("Aufruf:\n"));
    EXPECT_TRUE(runCli({"--help"}, locale("C.UTF-8", "de")).out.startsWith("Aufruf:\n"));
    EXPECT_TRUE(runCli({"--help"}, locale("C.UTF-8")).out.startsWith("usage:\n"));
    EXPECT_TRUE(runCli({"--help"}, locale("fr_FR.UTF-8")).out.startsWith("usage:\n"));
    // LANGUAGE lists the user's preferences in order: English first stays English on a German system.
    EXPECT_TRUE(runCli({"--help"}, locale("de_DE.UTF-8", "en:de")).out.startsWith("usage:\n"));
    EXPECT_TRUE(runCli({"--language", "en", "--help"}, locale("de_DE.UTF-8")).out.startsWith("usage:\n"));
}

TEST(CliLanguage, GermanReachesTheSdksParameterMessages) {
    const auto r = runCli(
        {"learn", "preset:flat", "--algorithm", "valueiteration", "--gamma", "1.5", "--steps", "1", "--language", "de"},
        locale("C.UTF-8"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("Parameter 'gamma': 1.5 liegt außerhalb des Bereichs [0, 1]")) << r.err.toStdString();
    const auto english = runCli(
        {"learn", "preset:flat", "--algorithm", "valueiteration", "--gamma", "1.5", "--steps", "1"}, locale("C.UTF-8"));
    EXPECT_TRUE(english.err.contains("parameter 'gamma': 1.5 is out of range [0, 1]")) << english.err.toStdString();
}

TEST(CliLanguage, GermanReachesTheWorldFileMessages) {
    const auto r = runCli({"solve", "preset:nope", "--language", "de"}, locale("C.UTF-8"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("preset:nope: unbekannte Vorgabe (bekannte Vorgaben: aima-4x3,")) << r.err.toStdString();
}

TEST(CliLanguage, AnUnknownLanguageIsAUsageError) {
    const auto r = runCli({"--language", "fr", "plugins"}, locale("C.UTF-8"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli: no translation for language 'fr' (available: en, de)\n");
}
