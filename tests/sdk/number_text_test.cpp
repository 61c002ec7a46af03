// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// shortestText(): the C library's strtof/strtod reading the text back is the independent check that no digit
// was lost; the few literal expectations are the texts a person would write for those values.
#include "sdk/number_text.h"

#include <gtest/gtest.h>

#include <QLocale>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

using crawlerlab::shortestText;

namespace {
template <typename Number>
bool sameBits(Number a, Number b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
}  // namespace

TEST(NumberText, ReadsBackToTheSameFloatAndDoubleBitForBit) {
    std::mt19937 random(7);
    std::uniform_int_distribution<uint32_t> floatBits;
    std::uniform_int_distribution<uint64_t> doubleBits;
    int checked = 0;
    for (int i = 0; i < 20000; ++i) {
        uint32_t fb = floatBits(random);
        uint64_t db = doubleBits(random);
        float f;
        double d;
        std::memcpy(&f, &fb, sizeof f);
        std::memcpy(&d, &db, sizeof d);
        if (!std::isfinite(f) || !std::isfinite(d)) continue;
        ++checked;
        const QByteArray ft = shortestText(f).toLatin1(), dt = shortestText(d).toLatin1();
        ASSERT_TRUE(sameBits(std::strtof(ft.constData(), nullptr), f)) << ft.constData();
        ASSERT_TRUE(sameBits(std::strtod(dt.constData(), nullptr), d)) << dt.constData();
    }
    EXPECT_GT(checked, 19000);
}

TEST(NumberText, WritesWhatAPersonWouldForOrdinaryValues) {
    EXPECT_EQ(shortestText(0.4f), "0.4");  // not 0.4000000059604645, the float widened to double
    EXPECT_EQ(shortestText(0.1f), "0.1");
    EXPECT_EQ(shortestText(-1.0f), "-1");
    EXPECT_EQ(shortestText(0.0), "0");
    EXPECT_EQ(shortestText(100000.0), "100000");          // no 1e+05 in a column of sums
    EXPECT_EQ(shortestText(-1031990.25), "-1031990.25");  // not -1.03199e+06
    EXPECT_EQ(shortestText(0.00001), "0.00001");
    EXPECT_EQ(shortestText(1e30f), "1e+30");
    EXPECT_EQ(shortestText(2.5e-7), "2.5e-07");
    EXPECT_EQ(shortestText(std::numeric_limits<float>::quiet_NaN()), "nan");
    EXPECT_EQ(shortestText(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(shortestText(-std::numeric_limits<float>::infinity()), "-inf");
}

TEST(NumberText, IgnoresTheLocale) {
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    const char* cLocale = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");  // where installed; C++ ignores it anyway
    EXPECT_EQ(shortestText(2.5), "2.5");
    EXPECT_EQ(shortestText(1234567.5f), "1234567.5");
    if (cLocale) std::setlocale(LC_NUMERIC, "C");
    QLocale::setDefault(before);
}
