// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "no_child_processes.h"

#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>

namespace crawlerlab::grading {

namespace {

#if defined(__x86_64__)
const __u32 kArchitecture = AUDIT_ARCH_X86_64;
#elif defined(__aarch64__)
const __u32 kArchitecture = AUDIT_ARCH_AARCH64;
#elif defined(__i386__)
const __u32 kArchitecture = AUDIT_ARCH_I386;
#else
const __u32 kArchitecture = 0;  // unknown: the filter is not installed
#endif

constexpr __u32 fails(int error) {
    return SECCOMP_RET_ERRNO | (static_cast<__u32>(error) & SECCOMP_RET_DATA);
}

sock_filter statement(__u16 code, __u32 k) {
    return {code, 0, 0, k};
}
sock_filter jump(__u16 code, __u32 k, __u8 yes, __u8 no) {
    return {code, yes, no, k};
}

}  // namespace

bool forbidChildProcesses(QString* why) {
#ifdef CRAWLERLAB_SANITIZED_BUILD
    // LeakSanitizer stops the process at exit with a tracer that it clones without CLONE_THREAD: the sanitizer
    // build (docs/sanitizers.md) grades without this limit, as it does without the memory limit.
    *why = QStringLiteral("the sanitizer build");
    return false;
#endif
    if (kArchitecture == 0) {
        *why = QStringLiteral("no seccomp filter for this processor");
        return false;
    }
    const __u32 number = offsetof(seccomp_data, nr);
    // The low 32 bits of clone's flags, on these little-endian processors (CLONE_THREAD is 0x10000).
    const __u32 flags = offsetof(seccomp_data, args);
    sock_filter program[] = {
        statement(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, arch)),
        // Another architecture's system calls (i386's int 0x80 on x86-64) are refused, numbers and all.
        jump(BPF_JMP | BPF_JEQ | BPF_K, kArchitecture, 1, 0),
        statement(BPF_RET | BPF_K, fails(ENOSYS)),
        statement(BPF_LD | BPF_W | BPF_ABS, number),
#ifdef __X32_SYSCALL_BIT
        jump(BPF_JMP | BPF_JGE | BPF_K, __X32_SYSCALL_BIT, 0, 1),
        statement(BPF_RET | BPF_K, fails(ENOSYS)),
#endif
#ifdef __NR_clone3
        jump(BPF_JMP | BPF_JEQ | BPF_K, __NR_clone3, 0, 1),
        statement(BPF_RET | BPF_K, fails(ENOSYS)),
#endif
#ifdef __NR_fork
        jump(BPF_JMP | BPF_JEQ | BPF_K, __NR_fork, 0, 1),
        statement(BPF_RET | BPF_K, fails(EPERM)),
#endif
#ifdef __NR_vfork
        jump(BPF_JMP | BPF_JEQ | BPF_K, __NR_vfork, 0, 1),
        statement(BPF_RET | BPF_K, fails(EPERM)),
#endif
        jump(BPF_JMP | BPF_JEQ | BPF_K, __NR_clone, 0, 4),
        statement(BPF_LD | BPF_W | BPF_ABS, flags),
        jump(BPF_JMP | BPF_JSET | BPF_K, CLONE_THREAD, 0, 1),
        statement(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
        statement(BPF_RET | BPF_K, fails(EPERM)),
        statement(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    };
    const sock_fprog filter = {static_cast<unsigned short>(sizeof program / sizeof program[0]), program};
    // Without CAP_SYS_ADMIN a filter needs no_new_privs, which the agent, with no set-user-id program to run,
    // does not miss.
    // TSYNC: every thread of the process gets the filter, also one a runtime started before.
    if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0 ||
        ::syscall(__NR_seccomp, SECCOMP_SET_MODE_FILTER, SECCOMP_FILTER_FLAG_TSYNC, &filter) != 0) {
        *why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    return true;
}

}  // namespace crawlerlab::grading
