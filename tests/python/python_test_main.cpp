// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The python agent tests' main(): the process starts Python before any plugin is loaded, as a Python program that
// imports crawlerlab has it, and leaves a marker in builtins; the plugin must use this interpreter (and find the
// marker) rather than start its own.
#include <gtest/gtest.h>

#pragma push_macro("slots")
#undef slots
#include <Python.h>
#pragma pop_macro("slots")

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    Py_InitializeEx(0);
    PyRun_SimpleString("import builtins\nbuiltins.crawlerlab_test_marker = 42\n");
    // As the plugin does after starting Python: from here on every thread takes the GIL for its calls only.
    PyThreadState* main = PyEval_SaveThread();
    const int result = RUN_ALL_TESTS();
    PyEval_RestoreThread(main);
    return result;
}
