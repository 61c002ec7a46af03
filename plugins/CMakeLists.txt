# SPDX-License-Identifier: MIT
# The in-tree plugins, each a thin adapter from core/ to the sdk interfaces. A plugin folder builds from its own
# sources and the libraries of sdk/, core/ and robotlink/; it never includes or compiles another plugin's files.
add_subdirectory(gridworld)
add_subdirectory(valueiteration)
add_subdirectory(qlearning)
add_subdirectory(crawler)
add_subdirectory(serial_crawler)
add_subdirectory(nnapprox)
if(CRAWLERLAB_PYTHON)
  add_subdirectory(python_agent)
endif()
