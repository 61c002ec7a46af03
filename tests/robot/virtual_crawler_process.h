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

#include "robotlink/robot_link.h"
#include "robotlink/serial_transport.h"

namespace crawlerlab::testing {

/**
 * crawlerlab-vcrawler on `port` (a symlink to its pseudo-terminal); start() again after stop() reuses the path.
 * Both wait for what they promise instead of for a fixed time: start() for the robot's answer to a Hello, stop()
 * for the port to vanish (a killed crawler's port goes with it, as an unplugged robot's device does).
 */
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
        // The firmware boots after the port appears, and bytes before that are lost: it is up when it answers.
        while (t.elapsed() < 20000 && process.state() != QProcess::NotRunning) {
            robot::SerialTransport transport;
            if (transport.open(port)) {
                robot::LinkOptions o;
                o.retries = 0;
                o.baseTimeoutMs = 1000;  // a crawler slowed to a tenth of real time answers in time too
                robot::RobotLink link(transport, o);
                try {
                    link.hello();
                    return true;
                } catch (const robot::LinkError&) {
                }
            }
            QThread::msleep(20);
        }
        return false;
    }
    /** Kills the crawler; false if its port is still there 10 s later. */
    bool stop() {
        if (process.state() != QProcess::NotRunning) {
            process.kill();
            process.waitForFinished(10000);
        }
        QElapsedTimer t;
        t.start();
        while (present(port) && t.elapsed() < 10000) QThread::msleep(5);
        return !present(port);
    }
    /** Whether `path` is there as a file or as a link, even one to a pseudo-terminal that has gone. */
    static bool present(const QString& path) {
        const QFileInfo f(path);
        return f.exists() || f.isSymLink();
    }
    QTemporaryDir dir;
    QString port;
    QProcess process;

private:
    QStringList extra_;
};

}  // namespace crawlerlab::testing
