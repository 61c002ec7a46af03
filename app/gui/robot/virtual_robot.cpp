// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/robot/virtual_robot.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <csignal>
#ifdef __linux__
#include <sys/prctl.h>
#endif

namespace crawlerlab::gui {

namespace {
const int kPollMs = 25;
const int kStartTimeoutMs = 15000;  // simavr loads the firmware in well under a second; a busy machine is slower
const QString kProgram = QStringLiteral("crawlerlab-vcrawler");
}  // namespace

VirtualRobot::VirtualRobot(QObject* parent) : QObject(parent) {
    process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
#ifdef __linux__
    // A window that is killed (or crashes) never runs its destructor: the kernel then ends the robot with it.
    process_.setChildProcessModifier([] { prctl(PR_SET_PDEATHSIG, SIGTERM); });
#endif
    waitForPort_.setInterval(kPollMs);
    connect(&waitForPort_, &QTimer::timeout, this, [this] {
        waited_ += kPollMs;
        if (QFileInfo::exists(port_)) {
            waitForPort_.stop();
            ready_ = true;
            emit started(port_);
        } else if (waited_ > kStartTimeoutMs) {
            waitForPort_.stop();
            stop();
            emit failed(tr("the virtual robot made no terminal within %1 s").arg(kStartTimeoutMs / 1000));
        }
    });
    connect(&process_, &QProcess::finished, this, &VirtualRobot::onFinished);
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error == QProcess::FailedToStart) {
            waitForPort_.stop();
            emit failed(tr("%1 does not start: %2").arg(process_.program(), process_.errorString()));
        }
    });
}

VirtualRobot::~VirtualRobot() {
    stop();
}

QString VirtualRobot::executable() {
    const QString given = qEnvironmentVariable("CRAWLERLAB_VCRAWLER");
    if (!given.isEmpty()) return QFileInfo(given).isExecutable() ? given : QString();
    QStringList folders{QCoreApplication::applicationDirPath()};
#ifdef CRAWLERLAB_BUILD_BIN_DIR
    folders << QStringLiteral(CRAWLERLAB_BUILD_BIN_DIR);
#endif
    for (const QString& folder : folders) {
        const QFileInfo candidate(QDir(folder).filePath(kProgram));
        if (candidate.isExecutable()) return candidate.absoluteFilePath();
    }
    return {};
}

bool VirtualRobot::start(const QString& surface, Speed speed, QString* error) {
    if (isRunning()) stop();
    const QString program = executable();
    if (program.isEmpty()) {
        if (error)
            *error = tr("%1 is not found next to this program (set CRAWLERLAB_VCRAWLER to its path)").arg(kProgram);
        return false;
    }
    folder_ = std::make_unique<QTemporaryDir>(QDir::temp().filePath(QStringLiteral("crawlerlab-robot-XXXXXX")));
    if (!folder_->isValid()) {
        if (error) *error = tr("no temporary folder for the virtual robot: %1").arg(folder_->errorString());
        return false;
    }
    port_ = folder_->filePath(QStringLiteral("crawler"));
    ready_ = false;
    stopping_ = false;
    waited_ = 0;
    process_.start(program,
                   {QStringLiteral("--pty"), port_, QStringLiteral("--surface"), surface, QStringLiteral("--speed"),
                    speed == Speed::Fast ? QStringLiteral("max") : QStringLiteral("realtime")});
    waitForPort_.start();
    return true;
}

void VirtualRobot::stop() {
    waitForPort_.stop();
    ready_ = false;
    if (process_.state() == QProcess::NotRunning) return;
    stopping_ = true;
    // SIGTERM first: the virtual robot removes its terminal's link on the way out.
    process_.terminate();
    if (!process_.waitForFinished(3000)) {
        process_.kill();
        process_.waitForFinished(3000);
    }
}

bool VirtualRobot::isRunning() const {
    return process_.state() != QProcess::NotRunning;
}

void VirtualRobot::onFinished(int exitCode, QProcess::ExitStatus status) {
    waitForPort_.stop();
    ready_ = false;
    if (stopping_) return;
    emit failed(status == QProcess::CrashExit ? tr("the virtual robot crashed")
                                              : tr("the virtual robot ended (exit code %1)").arg(exitCode));
}

}  // namespace crawlerlab::gui
