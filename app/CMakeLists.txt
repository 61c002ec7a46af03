# SPDX-License-Identifier: MIT
add_subdirectory(experiment)
add_subdirectory(export)
add_subdirectory(charts)
add_subdirectory(cli)
add_subdirectory(gui)
