# SPDX-License-Identifier: MIT
add_executable(crawlerlab-cli
    main.cpp
    arguments.cpp
    solve_command.cpp
    learn_command.cpp
    learning_loop.cpp
    world_text.cpp)
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_sdk)
target_compile_options(crawlerlab-cli PRIVATE -Wall -Wextra)
install(TARGETS crawlerlab-cli RUNTIME DESTINATION bin)
