# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# Experiments: the file format's errors, the paper's gamma experiment, thread-count independence, and the
# chart exports (PNG pixels, SVG re-read by QSvgRenderer, PDF structure). Its own main() makes the
# QApplication Qt Charts needs, so it links GTest::gtest, not gtest_main.
add_executable(experiment_tests
    experiment_export_test.cpp
    experiment_faults_test.cpp
    experiment_gamma_test.cpp
    experiment_spec_test.cpp
    nice_axis_test.cpp
    experiment_test_main.cpp
    experiment_test_support.h)
target_link_libraries(experiment_tests PRIVATE crawlerlab_charts Qt6::Svg GTest::gtest)
target_compile_definitions(experiment_tests PRIVATE CRAWLERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins"
                                                    CRAWLERLAB_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins/test-plugins")
add_dependencies(experiment_tests crawlerlab_gridworld crawlerlab_crawler crawlerlab_crawler_table crawlerlab_valueiteration
                 crawlerlab_qlearning crawlerlab_test_faulty crawlerlab_test_faulty_environment)
gtest_discover_tests(experiment_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
