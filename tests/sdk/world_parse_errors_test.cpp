// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Malformed world files (tests/data/worlds/): each must be refused with one
// line naming the file, the key path with row and column, and what was expected.
#include "world_test_support.h"

namespace crawlerlab {
namespace {

using testing::dataPath;

// The whole message, so a changed key path or wording shows up here.
void expectError(const char* file, const QString& afterSource) {
    QString error;
    const std::optional<World> w = loadWorld(dataPath(file), &error);
    EXPECT_FALSE(w.has_value()) << file;
    EXPECT_EQ(error.toStdString(), (dataPath(file) + QStringLiteral(": ") + afterSource).toStdString());
    EXPECT_FALSE(error.contains(QLatin1Char('\n'))) << "an error is one line";
}

TEST(WorldFileErrors, JsonSyntaxErrorGivesLineAndColumn) {
    expectError("syntax_error.world.json", QStringLiteral("line 5, column 4: invalid JSON: unterminated object"));
}

TEST(WorldFileErrors, TopLevelArrayIsNotAWorld) {
    expectError("not_an_object.world.json",
                QStringLiteral("expected a JSON object {\"format\": \"crawlerlab.world\", ...}, got an array"));
}

TEST(WorldFileErrors, EmptyFileSaysItIsEmpty) {
    expectError("empty.world.json", QStringLiteral("the file is empty (expected a JSON object)"));
}

TEST(WorldFileErrors, WrongFormatNamesTheExpectedFormat) {
    expectError("wrong_format.world.json",
                QStringLiteral("format: expected \"crawlerlab.world\", got \"crawler.world\""));
}

TEST(WorldFileErrors, OnlyVersionOneIsAccepted) {
    expectError("wrong_version.world.json", QStringLiteral("version: expected 1 (the only version there is), got 2"));
}

TEST(WorldFileErrors, MisspeltTopLevelKeyIsAnError) {
    expectError("unknown_key.world.json",
                QStringLiteral("colums: unknown key (expected one of format, version, name, description, rows, cols, "
                               "map, edges, slip, rewards, arrive, jumps, wind)"));
}

// A JSON reader keeps the last of two equal keys without a word; the loader refuses them like unknown keys.
TEST(WorldFileErrors, AKeyGivenTwiceIsAnError) {
    expectError("duplicate_key.world.json",
                QStringLiteral("rows: the key appears twice (a key may be given only once)"));
    expectError("duplicate_reward_action.world.json",
                QStringLiteral("rewards.right: the key appears twice (a key may be given only once)"));
    // "\u0074o" is "to" written with an escape: the same key.
    expectError("duplicate_jump_key.world.json",
                QStringLiteral("jumps[1].to: the key appears twice (a key may be given only once)"));
}

// The episode ends in a terminal, so nothing may leave it: a planner and a learner would disagree on the jump.
TEST(WorldFileErrors, AJumpFromATerminalIsAnError) {
    expectError("jump_from_terminal.world.json",
                QStringLiteral("jumps[1].from: cell [0,2] is a terminal: an episode ends there, so no jump can leave "
                               "it"));
}

TEST(WorldFileErrors, UnknownActionInsideRewardsIsAnError) {
    expectError("unknown_reward_action.world.json",
                QStringLiteral("rewards.jump: unknown key (expected one of up, down, left, right)"));
}

TEST(WorldFileErrors, NonNumericRewardNamesRowAndColumn) {
    expectError("reward_not_a_number.world.json", QStringLiteral("rewards.up[2][3]: expected a number, got \"x\""));
}

TEST(WorldFileErrors, RewardMatrixWithTooFewRowsSaysHowMany) {
    expectError("reward_rows.world.json", QStringLiteral("rewards.left: expected 5 rows, got 4"));
}

TEST(WorldFileErrors, RewardBeyondFloatRangeIsNotFinite) {
    expectError("reward_huge.world.json",
                QStringLiteral("rewards.down[0][1]: expected a finite number (at most 3.4e38 in size), got 1e+39"));
}

TEST(WorldFileErrors, RewardThatOverflowsADoubleIsASyntaxError) {
    // Qt's JSON parser refuses 1e999 itself, so this is reported with the line and column of the number.
    expectError("reward_infinite.world.json", QStringLiteral("line 6, column 33: invalid JSON: illegal number"));
}

TEST(WorldFileErrors, ShortArriveRowNamesTheRow) {
    expectError("arrive_columns.world.json", QStringLiteral("arrive[1]: expected 3 columns, got 2"));
}

TEST(WorldFileErrors, UnknownMapCellNamesRowAndColumn) {
    expectError("unknown_cell.world.json", QStringLiteral("map[1][4]: unknown cell 'X' (expected one of . # S T C)"));
}

TEST(WorldFileErrors, MapRowOfTheWrongLengthNamesTheRow) {
    expectError("map_row_length.world.json", QStringLiteral("map[2]: expected 4 cells, got 5"));
}

TEST(WorldFileErrors, SecondStartCellIsAnError) {
    expectError("two_starts.world.json", QStringLiteral("map[3][2]: a second start cell 'S' (the first is at [0,0])"));
}

TEST(WorldFileErrors, DefaultStartOnAWallIsAnError) {
    expectError("default_start_on_wall.world.json",
                QStringLiteral("map: no start cell 'S', and the default start [0,0] is a wall"));
}

TEST(WorldFileErrors, MissingRowsIsAnError) {
    expectError("rows_missing.world.json",
                QStringLiteral("rows: expected an integer from 1 to 1024, got nothing (the key is missing)"));
}

TEST(WorldFileErrors, ZeroRowsIsAnError) {
    expectError("rows_zero.world.json", QStringLiteral("rows: expected an integer from 1 to 1024, got 0"));
}

TEST(WorldFileErrors, FractionalRowsIsAnError) {
    expectError("rows_fraction.world.json", QStringLiteral("rows: expected an integer from 1 to 1024, got 2.5"));
}

TEST(WorldFileErrors, TooManyColumnsIsAnError) {
    expectError("cols_too_big.world.json", QStringLiteral("cols: expected an integer from 1 to 1024, got 2000"));
}

TEST(WorldFileErrors, UnknownEdgeRuleIsAnError) {
    expectError("edges_unknown.world.json", QStringLiteral("edges: expected \"block\" or \"bounce\", got \"wrap\""));
}

TEST(WorldFileErrors, SlipAboveOneIsAnError) {
    expectError("slip_out_of_range.world.json", QStringLiteral("slip: expected a probability from 0 to 1, got 1.5"));
}

TEST(WorldFileErrors, WindOfTheWrongLengthIsAnError) {
    expectError("wind_length.world.json", QStringLiteral("wind: expected 4 columns, got 3"));
}

TEST(WorldFileErrors, NegativeWindNamesTheColumn) {
    expectError("wind_negative.world.json", QStringLiteral("wind[2]: expected an integer from 0 to 127, got -1"));
}

TEST(WorldFileErrors, JumpOffTheGridIsAnError) {
    expectError("jump_off_grid.world.json", QStringLiteral("jumps[0].to: cell [3,1] is off the 3x3 grid"));
}

TEST(WorldFileErrors, JumpFromAWallIsAnError) {
    expectError("jump_on_wall.world.json", QStringLiteral("jumps[0].from: cell [1,1] is a wall"));
}

TEST(WorldFileErrors, MisspeltKeyInsideAJumpIsAnError) {
    expectError("jump_unknown_key.world.json",
                QStringLiteral("jumps[0].rewrad: unknown key (expected one of from, to, reward)"));
}

TEST(WorldFileErrors, TwoJumpsFromOneCellAreAnError) {
    expectError("jump_twice_from_one_cell.world.json",
                QStringLiteral("jumps[1].from: jumps[0] already leaves this cell"));
}

TEST(WorldFileErrors, MissingFileSaysWhyItCannotBeRead) {
    QString error;
    EXPECT_FALSE(loadWorld(dataPath("no_such.world.json"), &error).has_value());
    EXPECT_EQ(
        error.toStdString(),
        (dataPath("no_such.world.json") + QStringLiteral(": cannot read: No such file or directory")).toStdString());
}

TEST(WorldFileErrors, DirectoryIsNotAWorldFile) {
    QString error;
    EXPECT_FALSE(loadWorld(dataPath(""), &error).has_value());
    EXPECT_TRUE(error.endsWith(QLatin1String(": cannot read: it is a directory, not a file"))) << error.toStdString();
}

TEST(WorldFileErrors, UnknownPresetListsTheKnownOnes) {
    QString error;
    EXPECT_FALSE(loadWorld(QStringLiteral("preset:moon"), &error).has_value());
    EXPECT_EQ(error.toStdString(),
              "preset:moon: unknown preset (known presets: aima-4x3, cliff, flat, frozenlake-4x4, "
              "frozenlake-8x8, rough, sutton-3.5, sutton-4.1, windy)");
}

TEST(WorldFileErrors, ParseErrorsNameTheGivenSource) {
    QString error;
    EXPECT_FALSE(
        parseWorld("{\"format\": \"crawlerlab.world\", \"version\": 1, \"rows\": 1, \"cols\": 1, "
                   "\"rewards\": {\"up\": [[true]]}}",
                   QStringLiteral("flat.world.json"), &error));
    EXPECT_EQ(error.toStdString(), "flat.world.json: rewards.up[0][0]: expected a number, got true");
}

}  // namespace
}  // namespace crawlerlab
