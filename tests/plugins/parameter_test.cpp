// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/plugin/parameter.h"

#include <gtest/gtest.h>

using namespace crawlerlab;

namespace {
ParameterDescriptions learnerParameters() {
    return {ParameterDescription::real("gamma", "Discount", 0.9, 0, 1, "discount"),
            ParameterDescription::integer("episodes", "Episodes", 10, 1, 1000, "episodes"),
            ParameterDescription::boolean("decay", "Decay", false, "decay epsilon"),
            ParameterDescription::choice("variant", "Variant", {"qlearning", "sarsa"}, "qlearning", "variant"),
            ParameterDescription::text("world", "World", "preset:flat", "world")};
}

QString errorFor(const ParameterSet& given) {
    QString error;
    EXPECT_FALSE(resolveParameters(learnerParameters(), given, &error).has_value());
    return error;
}
}  // namespace

TEST(Parameters, DefaultsHoldEveryDescribedKey) {
    const ParameterSet defaults = defaultParameters(learnerParameters());
    EXPECT_EQ(defaults.size(), 5);
    EXPECT_DOUBLE_EQ(defaults.value("gamma").toDouble(), 0.9);
    EXPECT_EQ(defaults.value("variant").toString(), "qlearning");
}

TEST(Parameters, ResolvingCompletesMissingKeysWithDefaults) {
    QString error;
    const auto set = resolveParameters(learnerParameters(), {{"gamma", 0.95}}, &error);
    ASSERT_TRUE(set.has_value()) << error.toStdString();
    EXPECT_DOUBLE_EQ(set->value("gamma").toDouble(), 0.95);
    EXPECT_EQ(set->value("episodes").toLongLong(), 10);
    EXPECT_EQ(set->value("world").toString(), "preset:flat");
}

TEST(Parameters, TextFromTheCommandLineIsConvertedToTheDescribedType) {
    QString error;
    const auto set = resolveParameters(
        learnerParameters(), {{"gamma", "0.5"}, {"episodes", "20"}, {"decay", "true"}, {"variant", "sarsa"}}, &error);
    ASSERT_TRUE(set.has_value()) << error.toStdString();
    EXPECT_EQ(set->value("gamma").typeId(), QMetaType::Double);
    EXPECT_DOUBLE_EQ(set->value("gamma").toDouble(), 0.5);
    EXPECT_EQ(set->value("episodes").toLongLong(), 20);
    EXPECT_TRUE(set->value("decay").toBool());
    EXPECT_EQ(set->value("variant").toString(), "sarsa");
}

TEST(Parameters, AnOutOfRangeValueNamesTheKeyAndTheRange) {
    EXPECT_EQ(errorFor({{"gamma", 1.5}}), "parameter 'gamma': 1.5 is out of range [0, 1]");
    EXPECT_EQ(errorFor({{"episodes", 0}}), "parameter 'episodes': 0 is out of range [1, 1000]");
}

TEST(Parameters, AValueOfTheWrongTypeIsRejected) {
    EXPECT_EQ(errorFor({{"gamma", "abc"}}), "parameter 'gamma': 'abc' is not a number");
    EXPECT_EQ(errorFor({{"episodes", "2.5"}}), "parameter 'episodes': '2.5' is not an integer");
    EXPECT_EQ(errorFor({{"decay", "maybe"}}), "parameter 'decay': 'maybe' is not true or false");
}

TEST(Parameters, AChoiceMustBeOneOfItsChoices) {
    EXPECT_EQ(errorFor({{"variant", "expected-sarsa"}}),
              "parameter 'variant': 'expected-sarsa' is not one of qlearning, sarsa");
}

TEST(Parameters, AnUnknownKeyIsAnErrorThatListsTheKnownOnes) {
    EXPECT_EQ(errorFor({{"gama", 0.9}}), "unknown parameter 'gama' (known: gamma, episodes, decay, variant, world)");
}
