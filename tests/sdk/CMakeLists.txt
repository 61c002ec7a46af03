# SPDX-License-Identifier: MIT
# World files: parsing, errors, saving, the presets, and the published values they reproduce.
crawlerlab_add_test(sdk_world_tests
  SOURCES
    world_parse_errors_test.cpp
    world_robustness_test.cpp
    world_save_test.cpp
    atomic_save_test.cpp
    number_text_test.cpp
    world_presets_test.cpp
    world_oracle_paper_test.cpp
    world_oracle_books_test.cpp
    world_gamma_one_test.cpp
    input_file_test.cpp
    random_world_test.cpp
  LIBS crawlerlab_sdk)
