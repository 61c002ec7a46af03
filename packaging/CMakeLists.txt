# SPDX-License-Identifier: MIT
# What makes CrawlerLab an installed program around its binaries (docs/packaging.md): the manual pages, made at
# build time from each program's --help; the desktop entry with its icon, the MIME types of world and session
# files and the AppStream metadata; the documentation, the templates and the example files; and the Debian
# package made of all of it by CPack (`cmake --build build --target package`).
set(CRAWLERLAB_APP_ID org.crawlerlab.CrawlerLab)
# The sanitizer build checks the code, not what is shipped (and running its programs at build time would make
# a leak report a build failure).
if(CRAWLERLAB_SANITIZE)
  return()
endif()

# Manual pages: help2man runs each built program with --help and --version, so a page says what the program
# says and cannot drift from it. English whatever the builder's locale; offscreen, since the GUI needs no display
# for its help. Debian installs them compressed.
find_program(CRAWLERLAB_HELP2MAN help2man)
if(NOT CRAWLERLAB_HELP2MAN)
  message(FATAL_ERROR "help2man is needed for the manual pages (apt-get install help2man; scripts/setup.sh)")
endif()
find_program(CRAWLERLAB_GZIP gzip REQUIRED)
set(man_pages)
# crawlerlab_man_page(TARGET "WHAT IT IS" EXIT_CODES [VERSION_STRING V]): TARGET.1 and TARGET.1.gz from
# `TARGET --help` and `TARGET --version` (or V). EXIT_CODES is where its EXIT STATUS section comes from: a markdown
# file with an "Exit codes" table, HELP for the "Exit status:" block of its --help (man/exit_status.cmake), or
# NONE.
function(crawlerlab_man_page target what exit_codes)
  cmake_parse_arguments(P "" "VERSION_STRING" "" ${ARGN})
  set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${target}.1)
  # SEE ALSO names the other pages (not this one) and where the installed documentation is.
  set(others)
  foreach(other crawlerlab crawlerlab-cli crawlerlab-vcrawler)
    if(NOT other STREQUAL target)
      string(APPEND others ".BR ${other} (1),\n")
    endif()
  endforeach()
  set(CRAWLERLAB_MAN_OTHERS "${others}")
  configure_file(man/see-also.h2m.in ${CMAKE_CURRENT_BINARY_DIR}/man/${target}-see-also.h2m @ONLY)
  set(exit_status ${CMAKE_CURRENT_BINARY_DIR}/man/${target}-exit-status.h2m)
  set(exit_include --include=${exit_status})
  if(exit_codes STREQUAL "NONE")
    set(exit_source)
    set(exit_depends)
    set(exit_include)
  elseif(exit_codes STREQUAL "HELP")
    set(exit_source -DPROGRAM=$<TARGET_FILE:${target}>)
    set(exit_depends ${target})
  else()
    set(exit_source -DMARKDOWN=${exit_codes})
    set(exit_depends ${exit_codes})
  endif()
  set(exit_command)
  if(exit_source)
    set(exit_command COMMAND ${CMAKE_COMMAND} -E env LANGUAGE=en LC_ALL=C.UTF-8 ${CMAKE_COMMAND}
                     -DOUTPUT=${exit_status} ${exit_source} -P ${CMAKE_CURRENT_SOURCE_DIR}/man/exit_status.cmake)
  endif()
  set(version_option)
  if(P_VERSION_STRING)
    set(version_option --version-string=${P_VERSION_STRING})
  endif()
  add_custom_command(
      OUTPUT ${page} ${page}.gz
      ${exit_command}
      # By its name on the PATH, so that a usage line that prints argv[0] shows the name, not the build's path.
      COMMAND ${CMAKE_COMMAND} -E env LANGUAGE=en LC_ALL=C.UTF-8 QT_QPA_PLATFORM=offscreen
              "PATH=$<TARGET_FILE_DIR:${target}>:$ENV{PATH}"
              ${CRAWLERLAB_HELP2MAN} --no-info --section=1 --source=CrawlerLab "--name=${what}" ${version_option}
              ${exit_include} --include=${CMAKE_CURRENT_BINARY_DIR}/man/${target}-see-also.h2m
              --output=${page} ${target}
      # -n: no name or time stamp inside, so the same page compresses to the same bytes.
      COMMAND ${CRAWLERLAB_GZIP} -9nf -k ${page}
      DEPENDS ${target} ${exit_depends} ${CMAKE_CURRENT_SOURCE_DIR}/man/exit_status.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/man/${target}-see-also.h2m
      COMMENT "Manual page ${target}(1)"
      VERBATIM)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  set(man_pages ${man_pages} ${page} PARENT_SCOPE)
endfunction()
crawlerlab_man_page(crawlerlab-cli "every result of the CrawlerLab workbench on the command line"
                    ${PROJECT_SOURCE_DIR}/docs/cli.md)
if(TARGET crawlerlab-vcrawler)
  crawlerlab_man_page(crawlerlab-vcrawler "the Crawler robot's firmware in a simulator, behind a pseudo-terminal"
                      HELP)
endif()
if(CRAWLERLAB_BUILD_GUI)
  # The workbench's --version says "CrawlerLab VERSION", which help2man would take for the program's name.
  crawlerlab_man_page(crawlerlab "the CrawlerLab workbench: reinforcement learning around a crawling robot"
                      HELP VERSION_STRING ${PROJECT_VERSION})
endif()
add_custom_target(crawlerlab_man_pages ALL DEPENDS ${man_pages})
set(CRAWLERLAB_MAN_PAGES ${man_pages} CACHE INTERNAL "The generated manual pages (uncompressed), for the man-page test")

# The desktop: an entry that starts the workbench and opens world and session files, its icon (the SVG and PNGs
# rendered from it at build time with Qt Svg, for desktops that want bitmaps), the MIME types and the metadata
# that software centres show.
if(CRAWLERLAB_BUILD_GUI)
  add_executable(crawlerlab_render_icon render_icon.cpp)
  target_link_libraries(crawlerlab_render_icon PRIVATE Qt6::Gui Qt6::Svg)
  set(icon_sizes 16 24 32 48 64 128 256)
  set(icons)
  foreach(size ${icon_sizes})
    set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/${CRAWLERLAB_APP_ID}.png)
    add_custom_command(
        OUTPUT ${png}
        COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
                $<TARGET_FILE:crawlerlab_render_icon> ${CMAKE_CURRENT_SOURCE_DIR}/crawlerlab.svg ${size} ${png}
        DEPENDS crawlerlab_render_icon ${CMAKE_CURRENT_SOURCE_DIR}/crawlerlab.svg
        COMMENT "Icon ${size}x${size}"
        VERBATIM)
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    list(APPEND icons ${png})
  endforeach()
  add_custom_target(crawlerlab_icons ALL DEPENDS ${icons})
  install(FILES crawlerlab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
          RENAME ${CRAWLERLAB_APP_ID}.svg)
  install(FILES ${CRAWLERLAB_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CRAWLERLAB_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES crawlerlab-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME crawlerlab.xml)
endif()

# What a student or a teacher starts from: the plugin templates, the presets' world files to copy and edit, the
# experiment files of the exercises, the assignments the grader runs. And the documentation, with the Debian copyright file and changelog.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crawlerlab/templates)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crawlerlab/worlds)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crawlerlab/experiments)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assignments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crawlerlab/assignments)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CRAWLERLAB_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CRAWLERLAB_INSTALL_DOCDIR}/docs)
install(FILES ${PROJECT_SOURCE_DIR}/firmware/README.md DESTINATION ${CRAWLERLAB_INSTALL_DOCDIR}/firmware)
install(FILES debian/copyright DESTINATION ${CRAWLERLAB_INSTALL_DOCDIR})
set(changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz)
add_custom_command(OUTPUT ${changelog}
                   COMMAND ${CRAWLERLAB_GZIP} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${changelog}
                   DEPENDS debian/changelog VERBATIM)
add_custom_target(crawlerlab_changelog ALL DEPENDS ${changelog})
install(FILES ${changelog} DESTINATION ${CRAWLERLAB_INSTALL_DOCDIR})
install(FILES debian/lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME crawlerlab)

include(${CMAKE_CURRENT_SOURCE_DIR}/debian_package.cmake)
