// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/pty_bridge.h"

#include <fcntl.h>
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>

namespace crawlerlab {
namespace firmware {

namespace {

/**
 * Removes `link` when this process ends, however it ends: a child waits on a pipe whose only writer is this
 * process, so the pipe's end of file comes with our exit, even a SIGKILL. A killed robot's port must vanish,
 * as an unplugged robot's /dev/ttyUSB0 does: Linux hands the freed pseudo-terminal's number to the next program
 * that asks, and a host reconnecting through a stale link would talk to that program's robot instead.
 * The child also keeps `slave` open until the link is gone. Linux frees a pseudo-terminal's number only when
 * both ends are closed, so no other program can get ours while the link still names it: without this, a host
 * that closed its end after the kill could reconnect through the link in the moment before the child removes
 * it (long on a loaded machine) and reach whichever robot had just been given the number.
 */
bool removeLinkAtExit(const std::string& link, const char* target, int slave) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    const pid_t child = fork();
    if (child < 0) return false;
    if (child == 0) {
        // Only the pipe's reading end and the slave stay open here: the master must close when the parent dies
        // (the host's end then hangs up), and whoever reads the parent's output sees its end when the parent ends.
        for (int fd = 0; fd < 1024; ++fd)
            if (fd != fds[0] && fd != slave) close(fd);
        // Ctrl-C or a hang-up reaches the whole process group: this child ends with the parent, never before.
        for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(sig, SIG_IGN);
        char byte;
        ssize_t n;
        do n = read(fds[0], &byte, 1);
        while (n > 0 || (n < 0 && errno == EINTR));
        // A crawler started again on the same path has made its own link: leave that one.
        char now[128] = {};
        if (readlink(link.c_str(), now, sizeof now - 1) > 0 && std::strcmp(now, target) == 0) unlink(link.c_str());
        close(slave);  // only now may the number go to another program
        _exit(0);  // no atexit handlers (the sanitizers' leak check belongs to the parent)
    }
    close(fds[0]);  // the writing end stays open, unused, until this process ends
    return true;
}

/**
 * Whether `link` may be replaced by our symlink: nothing is there, or a symlink to a pseudo-terminal (a robot's
 * port, live or left behind). Anything else is the user's file, and the path was mistyped: it is never deleted.
 */
bool replaceable(const std::string& link) {
    struct stat st;
    if (lstat(link.c_str(), &st) != 0) return errno == ENOENT;
    if (!S_ISLNK(st.st_mode)) return false;
    char target[128] = {};
    return readlink(link.c_str(), target, sizeof target - 1) > 0 && std::strncmp(target, "/dev/pts/", 9) == 0;
}

/**
 * Whether `link` leads to a pseudo-terminal that is open: its node in /dev/pts/ lives while a program holds the
 * master side (another crawler's robot, on this path). Taking such a link over would leave that robot without a
 * port, and our exit would delete it; a link left behind leads nowhere and may be replaced.
 */
bool leadsToALivePseudoTerminal(const std::string& link, std::string& target) {
    char name[128] = {};
    if (readlink(link.c_str(), name, sizeof name - 1) <= 0) return false;
    target = name;
    struct stat st;
    return stat(link.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

}  // namespace

int openBridge(const std::string& link, const char* what, int& slave) {
    if (!link.empty() && !replaceable(link)) {
        std::fprintf(stderr, "crawlerlab-vcrawler: %s: something other than a pseudo-terminal's link is there; "
                     "it stays as it is\n", link.c_str());
        return -1;
    }
    std::string held;
    if (!link.empty() && leadsToALivePseudoTerminal(link, held)) {
        std::fprintf(stderr,
                     "crawlerlab-vcrawler: %s: a running program's pseudo-terminal (%s) is there, probably "
                     "another crawler's; stop it or give another path\n",
                     link.c_str(), held.c_str());
        return -1;
    }
    int master = -1;
    char name[128];
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0) return -1;
    termios t;
    tcgetattr(slave, &t);
    cfmakeraw(&t);  // binary frames: no echo, no line editing, no CR/LF mapping
    tcsetattr(slave, TCSANOW, &t);
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    if (!link.empty()) {
        unlink(link.c_str());
        if (symlink(name, link.c_str()) != 0) {
            std::perror("symlink");
            return -1;
        }
    }
    if (!link.empty() && !removeLinkAtExit(link, name, slave)) {
        std::perror("fork");
        return -1;
    }
    std::fprintf(stderr, "crawlerlab-vcrawler: %s %s%s%s\n", what, name, link.empty() ? "" : " -> ", link.c_str());
    return master;
}

}  // namespace firmware
}  // namespace crawlerlab
