// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The memory limit (RLIMIT_AS) is one process's: an agent that forked eight children could use eight times the
// limit, a hundred children a hundred times (and RLIMIT_NPROC does not bind a grader run as root). So the agent
// runs as one process: a seccomp filter, installed before the agent is loaded, refuses every new process
// (fork, vfork, a clone without CLONE_THREAD: EPERM) and lets threads through, which share the one address space
// the limit covers. clone3, whose flags a filter cannot read, answers ENOSYS, so that the C library starts its
// threads with clone instead.
#include <QString>

namespace crawlerlab::grading {

/** From now on this process and its threads can start threads but no process; false with `why` when not. */
bool forbidChildProcesses(QString* why);

}  // namespace crawlerlab::grading
