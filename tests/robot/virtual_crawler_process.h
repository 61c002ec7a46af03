// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// crawlerlab-vcrawler behind a pseudo-terminal for the robot tests; CRAWLERLAB_VCRAWLER is its path.
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>
#include <QThread>

namespace crawlerlab::testing {

/** crawlerlab-vcrawler on `port` (a symlink to its pseudo-terminal); start() again after stop() reuses the path. */
class VirtualCrawler {
public:
    explicit VirtualCrawler(QStringList extra) : extra_(std::move(extra)) { port = dir.filePath("crawler0"); }
    ~VirtualCrawler() { stop(); }
    bool start() {
        QFile::remove(port);
        process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        process.start(CRAWLERLAB_VCRAWLER, QStringList{"--pty", port} + extra_);
        QElapsedTimer t;
        t.start();
        while (!QFileInfo::exists(port) && t.elapsed() < 20000) QThread::msleep(20);
        QThread::msleep(300);  // the firmware boots: bytes before that are lost (a retry covers it anyway)
        return QFileInfo::exists(port);
    }
    void stop() {
        if (process.state() == QProcess::NotRunning) return;
        process.kill();
        process.waitForFinished(10000);
    }
    QTemporaryDir dir;
    QString port;
    QProcess process;

private:
    QStringList extra_;
};

}  // namespace crawlerlab::testing
