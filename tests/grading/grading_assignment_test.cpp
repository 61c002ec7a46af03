// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The assignment format: a good file reads as written, and every mistake a teacher can make is one line naming
// the file, the test and the key.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "app/grading/assignment.h"
#include "sdk/world_file.h"

namespace crawlerlab::grading {
namespace {

std::optional<Assignment> parse(const QByteArray& tests, QString* error, const QString& folder = QDir::tempPath()) {
    return parseAssignment(R"({"format": "crawlerlab-assignment-1", "name": "A", "tests": [)" + tests + "]}",
                           QStringLiteral("a.json"), folder, error);
}

QString errorOf(const QByteArray& tests) {
    QString error;
    EXPECT_FALSE(parse(tests, &error).has_value()) << tests.toStdString();
    return error;
}

TEST(GradingAssignment, AGoodFileReadsAsWritten) {
    QString error;
    const std::optional<Assignment> a = parse(
        R"({"name": "v", "check": "values", "world": "preset:cliff", "gamma": 0.5, "points": 3, "tolerance": 0.01,
            "planner": {"backup": "random", "sweep": "inplace", "sweeps": 4}, "parameters": {"sweeps": 4, "mode": "x"},
            "time_limit": 2, "memory_limit_mb": 256},
           {"name": "l", "check": "learning", "world": {"random": {"seed": 9, "rows": 3, "cols": 4, "walls": 1}},
            "episodes": 5, "seeds": [4, 5], "min_passing": 1, "max_return": -3})",
        &error);
    ASSERT_TRUE(a.has_value()) << error.toStdString();
    ASSERT_EQ(a->tests.size(), 2u);
    const GradingTest& v = a->tests[0];
    EXPECT_EQ(v.check, CheckKind::Values);
    EXPECT_DOUBLE_EQ(v.points, 3);
    EXPECT_FLOAT_EQ(*v.gamma, 0.5f);
    EXPECT_EQ(v.backup, core::Backup::RandomPolicy);
    EXPECT_EQ(v.sweep, core::SweepMode::InPlace);
    EXPECT_EQ(v.plannerSweeps, 4);
    EXPECT_EQ(v.parameters.value("sweeps").toString(), QStringLiteral("4"));
    EXPECT_EQ(v.world.cliWorld, QStringLiteral("preset:cliff"));
    EXPECT_DOUBLE_EQ(v.timeLimit, 2);
    EXPECT_EQ(v.memoryLimitMb, 256);
    const GradingTest& l = a->tests[1];
    EXPECT_EQ(l.seeds, (std::vector<uint32_t>{4, 5}));
    EXPECT_EQ(l.minPassing, 1);
    EXPECT_TRUE(l.world.random.has_value());
    EXPECT_TRUE(l.world.world == randomWorld(*l.world.random));
    EXPECT_DOUBLE_EQ(*l.maxReturn, -3);
    EXPECT_DOUBLE_EQ(a->totalPoints(), 4);
}

TEST(GradingAssignment, AWorldFileIsFoundBesideTheAssignment) {
    QTemporaryDir dir;
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("worlds")));
    QString error;
    ASSERT_TRUE(saveWorld(World::blank(2, 3), dir.filePath(QStringLiteral("worlds/small.world.json")), &error));
    const std::optional<Assignment> a = parse(
        R"({"name": "d", "check": "determinism", "world": "worlds/small.world.json", "steps": 3})", &error, dir.path());
    ASSERT_TRUE(a.has_value()) << error.toStdString();
    EXPECT_EQ(a->tests[0].world.world.cols, 3);
    EXPECT_EQ(a->tests[0].world.cliWorld, dir.filePath(QStringLiteral("worlds/small.world.json")));
}

TEST(GradingAssignment, EveryMistakeNamesTheFileTheTestAndTheKey) {
    const std::pair<const char*, const char*> cases[] = {
        {R"({"name": "x", "check": "values", "world": "preset:cliff", "gamma": 1, "points": -2})",
         R"(a.json: tests[0] "x": points: expected a number from 0 to 1000000, got -2)"},
        {R"({"name": "x", "check": "values", "world": "preset:cliff", "gamma": 1, "points": 0})",
         R"(a.json: tests[0] "x": points: expected a number above 0, got 0)"},
        {R"({"name": "x", "check": "determinism", "world": "preset:cliff"}, {"name": "x", "check": "determinism", "world": "preset:cliff"})",
         R"(a.json: tests[1] "x": name: another test has this name; each needs its own)"},
        {R"({"name": "x", "check": "values", "world": "missing.world.json", "gamma": 1})",
         R"(a.json: tests[0] "x": world: )"},
        {R"({"name": "x", "check": "values", "world": "preset:cliff"})",
         R"(a.json: tests[0] "x": gamma: missing (the planner's discount, 0 to 1))"},
        {R"({"name": "x", "check": "determinism", "world": "preset:cliff", "tolerance": 0.1})",
         R"(a.json: tests[0] "x": tolerance: not a key of a determinism test)"},
        {R"({"name": "x", "check": "value", "world": "preset:cliff"})",
         R"(a.json: tests[0] "x": check: expected one of values, policy, determinism, learning, cycle, got "value")"},
        {R"({"name": "x", "check": "learning", "world": "preset:cliff", "episodes": 3})",
         R"(a.json: tests[0] "x": path: a learning test needs path "optimal", min_return or max_return)"},
        {R"({"name": "x", "check": "determinism", "world": "preset:flat", "episodes": 3})",
         R"(a.json: tests[0] "x": episodes: preset:flat has no terminal cell and no dead end)"},
        {R"({"name": "x", "check": "determinism", "world": {"random": {"seed": 1, "rows": 2, "cols": 2, "walls": 4}}})",
         R"(a.json: tests[0] "x": world.random: 5 walls, terminals and cliffs do not fit beside the start on 2x2 cells)"},
        {R"({"name": "x", "check": "determinism", "world": {"random": {"rows": 2}}})",
         R"(a.json: tests[0] "x": world.random.seed: missing)"},
        {R"({"name": "x", "check": "determinism", "world": "preset:cliff", "seeds": 3, "min_passing": 4})",
         R"(a.json: tests[0] "x": min_passing: expected an integer from 1 to 3, got 4)"},
        {R"({"name": "x", "check": "values", "world": "preset:cliff", "gamma": 1, "parameters": {"gamma": 1}})",
         R"(a.json: tests[0] "x": parameters.gamma: give gamma beside parameters)"},
        {R"({"name": "x", "check": "determinism", "world": "preset:cliff", "seeds": [4, 5, 4]})",
         R"(a.json: tests[0] "x": seeds[2]: the seed 4 is listed twice)"},
        {R"({"name": "x", "check": "determinism", "world": "preset:cliff", "seeds": []})",
         R"(a.json: tests[0] "x": seeds: expected a count or a list of 1 to 1000 seeds, got an empty list)"},
        {R"({"name": " ", "check": "values"})", R"(a.json: tests[0]: name: expected the test's name, got " ")"},
        {R"(3)", R"(a.json: tests[0]: expected an object, got 3)"},
        {"{\"name\": \"a\\u001bb\", \"check\": \"values\"}",
         R"(a.json: tests[0]: name: the name holds a control or formatting character (U+001b))"},
        {R"({"name": "points", "check": "determinism", "world": "preset:cliff"})",
         R"(a.json: tests[0] "points": name: the summary CSV has a column of this name already; choose another)"},
        {R"({"name": "\u00e9", "check": "determinism", "world": "preset:cliff"},
            {"name": "e\u0301", "check": "determinism", "world": "preset:cliff"})",
         "a.json: tests[1] \"e\u0301\": name: another test has this name; each needs its own"},
        {R"({"name": "x", "check": "learning", "world": "preset:cliff", "gamma": 0.9, "episodes": 5,
            "min_return": 0, "max_return": -100})",
         R"(a.json: tests[0] "x": max_return: below min_return (0): no return could pass)"},
        // Half a character: no XML file can hold it, so the JUnit report would not be XML.
        {R"({"name": "a\ud800b", "check": "values"})",
         R"(a.json: tests[0]: name: the text holds a lone surrogate escape (such as \ud800), which is no character)"},
    };
    for (const auto& [tests, expected] : cases) {
        const QString error = errorOf(tests);
        EXPECT_TRUE(error.startsWith(QString::fromUtf8(expected))) << error.toStdString() << "\n" << expected;
    }
}

TEST(GradingAssignment, TheFileItselfIsChecked) {
    QString error;
    EXPECT_FALSE(parseAssignment("{", "a.json", ".", &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("a.json: "))) << error.toStdString();
    EXPECT_FALSE(parseAssignment(R"({"format": "crawlerlab-assignment-1", "tests": []})", "a.json", ".", &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("a.json: tests: expected a list of 1 to 1000 tests")))
        << error.toStdString();
    EXPECT_FALSE(parseAssignment(R"({"tests": [{}]})", "a.json", ".", &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("a.json: format: expected \"crawlerlab-assignment-1\"")))
        << error.toStdString();
    EXPECT_FALSE(parseAssignment(R"({"format": "crawlerlab-assignment-1", "name": "a", "name": "b", "tests": [{}]})",
                                 "a.json", ".", &error));
    EXPECT_EQ(error, QStringLiteral("a.json: the key \"name\" appears twice"));
    EXPECT_FALSE(parseAssignment(R"({"format": "crawlerlab-assignment-1", "test": []})", "a.json", ".", &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("a.json: test: unknown key"))) << error.toStdString();
    for (const char* key : {"name", "description"}) {
        const QByteArray file = QByteArray(R"({"format": "crawlerlab-assignment-1", ")") + key +
                                R"(": "A\udc00", "tests": [{"name": "t", "check": "values"}]})";
        EXPECT_FALSE(parseAssignment(file, "a.json", ".", &error));
        EXPECT_EQ(error, QStringLiteral("a.json: %1: the text holds a lone surrogate escape (such as \\ud800), "
                                        "which is no character")
                             .arg(QLatin1String(key)));
    }
    EXPECT_FALSE(parseAssignment(
        R"({"format": "crawlerlab-assignment-1", "name": "a\nb", "tests": [{"name": "t", "check": "values"}]})",
        "a.json", ".", &error));
    EXPECT_EQ(error, QStringLiteral("a.json: name: the name holds a control or formatting character (U+000a)"));
    EXPECT_FALSE(loadAssignment(QStringLiteral("/nonexistent/a.json"), &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("/nonexistent/a.json: "))) << error.toStdString();
}

}  // namespace
}  // namespace crawlerlab::grading
