// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Python's and pybind11's headers in a Qt program: Qt defines `slots` as a macro, which Python's object.h uses
// as a member name (PyType_Spec::slots). Every file of this plugin includes Python through here.
#pragma push_macro("slots")
#undef slots
#include <pybind11/embed.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#pragma pop_macro("slots")
