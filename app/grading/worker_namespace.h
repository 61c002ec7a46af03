// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A student's agent must not be able to signal the grader: os.kill(os.getppid(), SIGSTOP) from one submission
// would stop the grading of the whole class. So the worker runs the agent in new user and PID namespaces
// (unshare(2); unprivileged on Linux where user namespaces are allowed, as on Debian 12): there the grader has
// no pid the agent could name, the agent's parent is the namespace's init, which ignores every signal sent from
// inside, and when the run ends the kernel ends whatever the agent forked. A mount namespace, where one can be
// made, hides the terminals in /dev/pts.
//
//   grader ── worker (the grader's child; waits, then ends as the agent ended)
//               └── init of the new namespace (pid 1; waits for the agent, reports its status)
//                     └── the agent's process (pid 2), which runs the job
#include <QString>

namespace crawlerlab::grading {

/**
 * Called by the worker before it loads the agent. Returns true in the agent's process, inside the namespaces;
 * the worker's own process does not return, it exits as the agent's process did (the same exit code or
 * signal). Returns false, with `why`, when the namespaces cannot be made; the caller then runs the agent itself.
 */
bool enterAgentNamespace(QString* why);

/** Whether workers can enter the namespaces on this system (a quick probe in a child); `why` when not. */
bool agentNamespaceAvailable(QString* why);

}  // namespace crawlerlab::grading
