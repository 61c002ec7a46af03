# SPDX-License-Identifier: MIT
# Every tr() text of the sources is in the German translation and translated (docs/user-guide.md,
# "Translating CrawlerLab"): lupdate runs on a copy of the .ts, which must come out with nothing new or unfinished.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME translations.GermanIsComplete
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.py
                 --lupdate $<TARGET_FILE:Qt6::lupdate> --ts ${PROJECT_SOURCE_DIR}/translations/crawlerlab_de.ts
                 --work ${CMAKE_CURRENT_BINARY_DIR} -- ${CRAWLERLAB_LUPDATE_ARGS})
