# SPDX-License-Identifier: MIT
# The in-tree plugins, each a thin adapter from core/ to the sdk interfaces.
add_subdirectory(gridworld)
add_subdirectory(valueiteration)
add_subdirectory(qlearning)
add_subdirectory(crawler_robot)
add_subdirectory(nnapprox)
