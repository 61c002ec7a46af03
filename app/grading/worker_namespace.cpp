// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "worker_namespace.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace crawlerlab::grading {

namespace {

bool writeText(const char* path, const char* text) {
    const int fd = ::open(path, O_WRONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const ssize_t n = ::write(fd, text, std::strlen(text));
    ::close(fd);
    return n == static_cast<ssize_t>(std::strlen(text));
}

// Inside the new user namespace the worker keeps its own user and group (mapped to themselves), so that files
// and Python see the same owner as outside; it gains no rights outside the namespace.
bool mapOwnIds() {
    char uid[64], gid[64];
    std::snprintf(uid, sizeof uid, "%u %u 1\n", static_cast<unsigned>(::geteuid()), static_cast<unsigned>(::geteuid()));
    std::snprintf(gid, sizeof gid, "%u %u 1\n", static_cast<unsigned>(::getegid()), static_cast<unsigned>(::getegid()));
    // Before the unshare the ids are still the outside ones; read them now, write the maps after.
    if (::unshare(CLONE_NEWUSER | CLONE_NEWPID) != 0) return false;
    return writeText("/proc/self/setgroups", "deny") && writeText("/proc/self/uid_map", uid) &&
           writeText("/proc/self/gid_map", gid);
}

// The teacher's terminals are files the agent's user may write (/dev/pts/N, mode 620 for its owner): a student's
// agent could print a forged report on the terminal the grader runs in. In a mount namespace of the agent's own
// an empty folder covers /dev/pts (the agent needs no terminal: its standard streams are /dev/null and a
// file). Best effort: where the mount namespace cannot be made, the agent runs without it (false).
bool hideTerminals() {
    if (::unshare(CLONE_NEWNS) != 0) return false;
    // Private first, so that the covering mount stays in this namespace.
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return false;
    ::mount("crawlerlab-no-terminals", "/dev/pts", "tmpfs", MS_NOSUID | MS_NODEV | MS_NOEXEC | MS_RDONLY,
            "size=4k,mode=555");
    return true;
}

int waitFor(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return status;
}

// Ends this process the way `status` says a child ended: its exit code, or its signal.
[[noreturn]] void endAs(int status) {
    if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        ::signal(signal, SIG_DFL);
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, signal);
        ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
        ::raise(signal);
    }
    ::_exit(WIFEXITED(status) ? WEXITSTATUS(status) : 3);
}

}  // namespace

bool enterAgentNamespace(QString* why) {
    if (!mapOwnIds()) {
        *why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    const bool ownMounts = hideTerminals();
    // The namespace's init cannot pass on a signal by dying of it (init ignores its own signals), so it reports
    // the agent's wait status to the worker over a pipe.
    int status[2];
    if (::pipe2(status, O_CLOEXEC) != 0) {
        *why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    const pid_t init = ::fork();
    if (init < 0) {
        *why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    if (init > 0) {
        ::close(status[1]);
        const int initStatus = waitFor(init);
        int agentStatus = 0;
        if (::read(status[0], &agentStatus, sizeof agentStatus) != static_cast<ssize_t>(sizeof agentStatus))
            endAs(initStatus);  // init itself was killed (the time limit): so was the agent
        endAs(agentStatus);
    }
    ::close(status[0]);
    const pid_t agent = ::fork();
    if (agent == 0) {
        ::close(status[1]);
        // The agent's /proc shows its own PID namespace: no other process, so neither the grader's command
        // line (the assignment's path, with its hidden seeds; the outputs' names) nor any other student's.
        if (ownMounts) ::mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, nullptr);
        return true;
    }
    const int agentStatus = agent < 0 ? (3 << 8) : waitFor(agent);
    if (::write(status[1], &agentStatus, sizeof agentStatus) < 0) ::_exit(3);
    ::_exit(0);  // init's end ends everything else in the namespace: whatever the agent forked
}

bool agentNamespaceAvailable(QString* why) {
    const pid_t child = ::fork();
    if (child < 0) {
        *why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    if (child == 0) ::_exit(::unshare(CLONE_NEWUSER | CLONE_NEWPID) == 0 ? 0 : errno);
    const int status = waitFor(child);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
    *why = QString::fromLocal8Bit(std::strerror(WIFEXITED(status) ? WEXITSTATUS(status) : EPERM));
    return false;
}

}  // namespace crawlerlab::grading
