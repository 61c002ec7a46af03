// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Faults a save must survive, made in a child process (EXPECT_EXIT) so that
// they do not reach the other tests: a folder that cannot be written even by
// root, and a disk that is full after `bytes` bytes of a file.
#include <linux/capability.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <QDir>
#include <QStringList>

namespace crawlerlab::testing {

/** Root ignores directory permissions; dropping that privilege makes a read-only folder mean the same for everyone. */
inline bool dropFileOverridePrivileges() {
    if (geteuid() != 0) return true;
    __user_cap_header_struct header = {_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[2] = {};
    if (syscall(SYS_capget, &header, data) != 0) return false;
    for (int cap : {CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH, CAP_FOWNER}) {
        data[cap / 32].effective &= ~(1u << (cap % 32));
        data[cap / 32].permitted &= ~(1u << (cap % 32));
    }
    return syscall(SYS_capset, &header, data) == 0;
}

/**
 * From now on no file of this process grows past `bytes`: a write beyond fails
 * with EFBIG ("File too large"), as one on a full disk fails with ENOSPC.
 * SIGXFSZ is ignored so that the write fails instead of killing the process.
 * Call endFullDisk() before printing what the child found.
 */
inline bool simulateFullDiskAfter(rlim_t bytes) {
    signal(SIGXFSZ, SIG_IGN);
    rlimit limit = {};
    if (getrlimit(RLIMIT_FSIZE, &limit) != 0) return false;
    limit.rlim_cur = bytes;  // the soft limit only, so that endFullDisk() may lift it again
    return setrlimit(RLIMIT_FSIZE, &limit) == 0;
}

/** Lifts simulateFullDiskAfter(): EXPECT_EXIT captures the child's stderr in a file, which the limit cuts short. */
inline void endFullDisk() {
    rlimit limit = {};
    getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_FSIZE, &limit);
}

/** The names in `dir`, to show that a failed save left no temporary file behind. */
inline QStringList filesIn(const QString& dir) {
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

}  // namespace crawlerlab::testing
