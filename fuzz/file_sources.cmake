# SPDX-License-Identifier: MIT
# The world-file and session-file sources the fuzz targets (fuzz/) and their regression tests (tests/fuzz/)
# compile themselves, instrumented, instead of linking the sdk and GUI libraries. One list for both.
set(CRAWLERLAB_FUZZ_FILE_SOURCES
    ${PROJECT_SOURCE_DIR}/sdk/atomic_save.cpp
    ${PROJECT_SOURCE_DIR}/sdk/input_file.cpp
    ${PROJECT_SOURCE_DIR}/sdk/json_duplicate_keys.cpp
    ${PROJECT_SOURCE_DIR}/sdk/world.cpp
    ${PROJECT_SOURCE_DIR}/sdk/world_file.cpp
    ${PROJECT_SOURCE_DIR}/sdk/world_json_read.cpp
    ${PROJECT_SOURCE_DIR}/sdk/world_parse.cpp
    ${PROJECT_SOURCE_DIR}/sdk/world_write.cpp
    ${PROJECT_SOURCE_DIR}/app/gui/session_file.cpp)
