// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The folder of a student's agent file, as Python sees it: first on sys.path, so that helper modules beside the
// file import as they would when the file runs as a script, and read again at every load of an agent. Python
// keeps an imported module for the whole process, so without this an edited helper.py would stay as it was
// until the program restarts, and another folder's agent asking for its own helper.py would get the first one.
#include <QString>

namespace crawlerlab::python {

/**
 * Forgets (from sys.modules) the modules imported from the folders of every agent file loaded so far and from
 * `folder`, then puts `folder` first on sys.path. Only modules that Python found through such a folder's
 * sys.path entry are forgotten (helper.py, a package beside the file), never the standard library or an
 * installed package that lies below it. The GIL held.
 */
void prepareScriptFolder(const QString& folder);

}  // namespace crawlerlab::python
