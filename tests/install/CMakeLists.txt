# SPDX-License-Identifier: MIT
# A student's plugin as the tutorial builds it: the template (templates/agent-plugin) is built out of tree
# against the SDK installed from this build, loaded by the installed crawlerlab-cli through
# CRAWLERLAB_PLUGIN_PATH, and learns a policy on the cliff that reaches the goal. Every path comes from
# this build, so it runs the same in CI's build/ as in any other build folder.
# In the sanitizer build the template is compiled with the same sanitizers (cmake/Sanitizers.cmake), so the
# student's code is checked too; the installed SDK itself does not impose them.
set(CRAWLERLAB_TEMPLATE_CXX_FLAGS "")
if(CRAWLERLAB_SANITIZE)
  list(JOIN CRAWLERLAB_SANITIZER_FLAGS " " CRAWLERLAB_TEMPLATE_CXX_FLAGS)
endif()
add_test(NAME install.TemplatePluginBuiltAgainstTheInstalledSdkLearnsTheCliff
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONFIG=$<CONFIG>
                 -DTEMPLATE_DIR=${PROJECT_SOURCE_DIR}/templates/agent-plugin
                 -DWORLD_FILE=${PROJECT_SOURCE_DIR}/worlds/cliff.world.json
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/template-plugin
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DQT_DIR=${Qt6_DIR}
                 "-DCXX_FLAGS=${CRAWLERLAB_TEMPLATE_CXX_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/template_plugin_test.cmake)
# It installs the whole build and compiles a plugin: generous, though it takes about 15 s.
set_tests_properties(install.TemplatePluginBuiltAgainstTheInstalledSdkLearnsTheCliff PROPERTIES TIMEOUT 300)

# The Debian package built from this build, unpacked with dpkg -x, every program run from the unpacked root
# (package_test.sh says what it checks). Only where there is a package: a /usr build with the GUI and the
# firmware (scripts/setup.sh configures so); the sanitizer build has no packaging.
if(TARGET crawlerlab AND TARGET crawlerlab-vcrawler AND CMAKE_INSTALL_PREFIX STREQUAL "/usr" AND NOT CRAWLERLAB_SANITIZE)
  add_test(NAME install.DebianPackageUnpackedRunsItsProgramsAndPassesLintian
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/debian-package ${PROJECT_VERSION} ${CMAKE_INSTALL_LIBDIR}
                   ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} ${Qt6_DIR})
  # CPack installs and strips the whole build, lintian reads the package: about 90 s, alone on a core.
  set_tests_properties(install.DebianPackageUnpackedRunsItsProgramsAndPassesLintian PROPERTIES TIMEOUT 400)
endif()
