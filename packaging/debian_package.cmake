# SPDX-License-Identifier: MIT
# The Debian package: CPack's DEB generator over the install rules, from the build the tests ran on.
#   cmake --build build --target package      ->  build/crawlerlab_<version>-<release>_<arch>.deb
# CPack rather than a debian/ folder for dpkg-buildpackage: the install rules are already the one description
# of the layout, and CPack packs the existing build instead of configuring and compiling everything again (the
# test command builds the package on every run). The build must be configured with CMAKE_INSTALL_PREFIX=/usr, so
# that GNUInstallDirs gives Debian's multiarch libdir (scripts/setup.sh does).
set(CRAWLERLAB_PACKAGE_RELEASE 1 CACHE STRING "The Debian revision of the package")
set(CRAWLERLAB_PACKAGE_MAINTAINER "CrawlerLab developers <crawlerlab@example.org>"
    CACHE STRING "The package's Maintainer field: whoever builds and distributes it")

# The changelog's newest entry names the version the package has: they must agree.
set(package_version ${PROJECT_VERSION}-${CRAWLERLAB_PACKAGE_RELEASE})
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog newest LIMIT_COUNT 1)
if(NOT newest MATCHES "^crawlerlab \\(${package_version}\\) ")
  message(FATAL_ERROR "packaging/debian/changelog starts with '${newest}', not with version ${package_version}: "
                      "add an entry for it")
endif()
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  message(STATUS "No package target: a Debian package wants -DCMAKE_INSTALL_PREFIX=/usr (not ${CMAKE_INSTALL_PREFIX})")
  return()
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME crawlerlab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "CrawlerLab developers")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR})
# Only what the install rules name; the binaries without their symbols (the robot's AVR images are files, not
# targets, and keep theirs: avr-gdb on the virtual crawler uses them).
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${CRAWLERLAB_PACKAGE_RELEASE})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CRAWLERLAB_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "reinforcement-learning lab around a crawling robot")
set(CPACK_PACKAGE_DESCRIPTION
    "CrawlerLab teaches value iteration and Q-learning in the classroom around the
Crawler, a little robot with a two-joint arm that learns to crawl forward in a
few seconds. The workbench shows the value table with the greedy policy and
its cycle, the reward and world editor, learning curves and the robot itself.

The package has the workbench (crawlerlab), the command line (crawlerlab-cli)
for batch runs, experiments and the robot's serial link, the robot's firmware
images with a virtual robot that runs them in a simulator
(crawlerlab-vcrawler), the algorithm and environment plugins, and the SDK
(headers, library, CMake package and a template) for students' own plugins.")
# Depends: what dpkg-shlibdeps reads off the programs, the library and the plugins. The SDK library is in the
# package, so it gets a shlibs file for the plugins that students build against it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module (python/) is built for this one Python version's ABI and imports numpy: what dpkg-shlibdeps
# cannot see (lintian: python-package-missing-depends-on-python).
if(TARGET crawlerlab_python)
  math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), \
python3 (<< ${Python3_VERSION_MAJOR}.${next_minor}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY "=")
# The library in the libdir wants the ldconfig trigger (lintian: lacks-ldconfig-trigger). CPack still writes its
# own postinst and postrm that call ldconfig; that is redundant, and only a lintian warning.
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/debian/triggers)
# Recommends: avrdude for `crawlerlab-cli robot flash`, Qt's own German texts for the GUI's dialogs.
# Suggests: what building a plugin against the SDK needs.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "avrdude, qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, g++, qt6-base-dev")
include(CPack)
