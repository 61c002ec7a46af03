// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An output of the grader (--summary, --junit), fixed before anyone is graded. The agents run for minutes as the
// grader's user and can read its command line (/proc/<pid>/cmdline), so by the time the grader writes, the name
// it was given may have become a FIFO (the write would block for ever) or a link to another file. So what the
// name means is decided first: `-` is standard output; a pipe or a device the user gave (/dev/stdout, a FIFO a
// script reads) is opened then and written through that descriptor; anything else is a regular file in a folder
// the grader opens then, and at the end a new file is made in that folder (O_EXCL, never following a link) and
// renamed over the name: whatever appeared at the name meanwhile is replaced, never opened or followed.
#include <QByteArray>
#include <QString>
#include <memory>

namespace crawlerlab::grading {

class OutputTarget {
public:
    enum class Kind { StandardOutput, Descriptor, RegularFile };

    /** Fixes what `path` is; nullptr with `error` (the system's words) when it cannot be written. */
    static std::unique_ptr<OutputTarget> open(const QString& path, QString* error);
    ~OutputTarget();
    OutputTarget(const OutputTarget&) = delete;
    OutputTarget& operator=(const OutputTarget&) = delete;

    Kind kind() const { return kind_; }

    /** Writes `data` (for StandardOutput: the caller prints it); false with the system's words. */
    bool write(const QByteArray& data, QString* error);

private:
    OutputTarget(Kind kind, int fd, const QByteArray& name) : kind_(kind), fd_(fd), name_(name) {}
    bool replaceFile(const QByteArray& data, QString* error);

    Kind kind_;
    int fd_;           ///< the pipe or device, or the folder of the regular file; -1 for standard output
    QByteArray name_;  ///< the regular file's name in that folder
    int mode_ = -1;    ///< the permissions of the file it replaces, if there was one
};

}  // namespace crawlerlab::grading
