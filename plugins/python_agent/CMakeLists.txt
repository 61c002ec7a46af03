# SPDX-License-Identifier: MIT
# The python agent plugin: embeds CPython (libpython through pybind11's embed target) and runs a student's
# class Agent from a .py file. The crawlerlab Python module (python/) may load it into a Python process, where
# it uses that process's interpreter instead of starting one.
crawlerlab_add_plugin(crawlerlab_python_agent
  SOURCES
    call_watch.cpp
    call_watch.h
    python_agent.cpp
    python_agent.h
    python_agent_plugin.cpp
    python_agent_plugin.h
    python_error.cpp
    python_error.h
    python_headers.h
    python_interpreter.cpp
    python_interpreter.h
    python_script.cpp
    python_script.h
    python_values.cpp
    python_values.h
    script_folder.cpp
    script_folder.h
    script_parameters.cpp
    script_parameters.h
    plugin.json
  LIBS pybind11::embed
  INSTALL)
