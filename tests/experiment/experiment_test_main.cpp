// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// GoogleTest with a QApplication (Qt Charts needs one). The offscreen platform must be chosen before the
// QApplication exists, also when gtest_discover_tests lists the tests at build time without a display.
#include <gtest/gtest.h>

#include <QApplication>

#include "app/charts/chart_export.h"

int main(int argc, char** argv) {
    crawlerlab::charts::useOffscreenPlatformIfUnset();
    QApplication application(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
