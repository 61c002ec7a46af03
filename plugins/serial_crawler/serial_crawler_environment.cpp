// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "serial_crawler_environment.h"

#include <QAbstractEventDispatcher>
#include <chrono>
#include <stdexcept>

#include "core/types.h"

namespace crawlerlab {

namespace proto = core::protocol;

namespace {
qint64 nowMs() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

void add(robot::LinkStats& sum, const robot::LinkStats& s) {
    sum.framesGood += s.framesGood;
    sum.framesBad += s.framesBad;
    sum.framesRetried += s.framesRetried;
    sum.naks += s.naks;
    sum.telemetry += s.telemetry;
    sum.telemetryLost += s.telemetryLost;
    sum.bytesSent += s.bytesSent;
    sum.bytesReceived += s.bytesReceived;
    sum.seconds += s.seconds;
}
}  // namespace

SerialCrawlerEnvironment::SerialCrawlerEnvironment(SerialCrawlerOptions options) : options_(std::move(options)) {
    if (options_.port.isEmpty()) {
        rows_ = cols_ = 5;  // the robot's grid until a Hello says otherwise
        lastError_ = QStringLiteral("serial-crawler: no port given (port=/dev/ttyUSB0 or the virtual crawler's path)");
    }
}

SerialCrawlerEnvironment::~SerialCrawlerEnvironment() {
    dropConnection();
}

void SerialCrawlerEnvironment::dropConnection() {
    if (link_) add(previous_, link_->stats());
    // A QSerialPort must be closed and destroyed in the thread that opened it, where its notifiers are registered
    // with that thread's event loop (a window's): from another thread, that event loop is asked to do it.
    QAbstractEventDispatcher* owner =
        thread_ && thread_ != QThread::currentThread() ? QAbstractEventDispatcher::instance(thread_) : nullptr;
    if (owner && transport_) {
        QMetaObject::invokeMethod(
            owner,
            [link = link_.release(), transport = transport_.release()] {
                delete link;
                delete transport;
            },
            Qt::QueuedConnection);
        return;
    }
    link_.reset();
    transport_.reset();
}

void SerialCrawlerEnvironment::releaseForRunner() {
    // The window's thread checks and resets the robot (create, a runner's setup); the steps come from the runner's
    // own thread, which then opens its own connection, on a port this thread has closed (a port opens once).
    if (!link_ || !QAbstractEventDispatcher::instance(QThread::currentThread())) return;
    dropConnection();
    checkedOnly_ = true;
}

bool SerialCrawlerEnvironment::connect(QString* error) {
    if (options_.port.isEmpty()) {
        if (error) *error = lastError_;
        return false;
    }
    if (!open(error)) return false;
    const proto::HelloInfo& h = link_->info();
    rows_ = h.rows;
    cols_ = h.cols;
    if (!(h.capabilities & proto::CapRemoteStepping)) {
        if (error) *error = QString("%1: the robot does not support remote stepping").arg(options_.port);
        return false;
    }
    // A QSerialPort belongs to the thread that opened it and must be closed and destroyed there: this check's
    // connection is let go here, and the thread that steps (a runner's own) opens its own at its first call.
    // Destroyed from the runner's thread instead, the port left its notifier behind in this thread's event loop.
    dropConnection();
    checkedOnly_ = true;
    return true;
}

bool SerialCrawlerEnvironment::open(QString* error) {
    lastAttemptMs_ = nowMs();
    dropConnection();
    transport_ = std::make_unique<robot::SerialTransport>();
    thread_ = QThread::currentThread();
    if (!transport_->open(options_.port, options_.baud)) {
        if (error) *error = QString("%1: %2").arg(options_.port, transport_->error());
        return false;
    }
    robot::LinkOptions o;
    o.retries = options_.retries;
    o.baseTimeoutMs = options_.timeoutMs;
    auto link = std::make_unique<robot::RobotLink>(*transport_, o);
    try {
        const proto::HelloInfo h = link->hello();
        if (rows_ != 0 && (h.rows != rows_ || h.cols != cols_)) {
            if (error)
                *error = QString("%1: the robot now has a %2x%3 grid, not %4x%5")
                             .arg(options_.port)
                             .arg(h.rows)
                             .arg(h.cols)
                             .arg(rows_)
                             .arg(cols_);
            return false;
        }
    } catch (const robot::LinkError& e) {
        if (error)
            *error = QString("%1: no Hello from the robot: %2").arg(options_.port, QString::fromStdString(e.what()));
        transport_->close();
        return false;
    }
    link_ = std::move(link);
    return true;
}

bool SerialCrawlerEnvironment::ensureConnected() {
    if (options_.port.isEmpty()) return false;  // lastError_ says so
    // A QSerialPort belongs to the thread that opened it: a runner's thread opens its own.
    if (link_ && thread_ == QThread::currentThread()) return true;
    const qint64 deadline = nowMs() + options_.reconnectMs;
    for (;;) {
        const qint64 wait = lastAttemptMs_ + options_.reconnectPeriodMs - nowMs();
        // The first open after connect()'s check is no reconnection, and does not wait.
        const bool wasConnected = link_ != nullptr || checkedOnly_;
        checkedOnly_ = false;
        if (!wasConnected && wait > 0) {
            if (nowMs() + wait > deadline) break;
            QThread::msleep(static_cast<unsigned long>(wait));
        }
        QString error;
        if (open(&error)) {
            if (!wasConnected) ++reconnects_;
            lastError_.clear();
            return true;
        }
        lastError_ = "disconnected: " + error;
        if (nowMs() >= deadline) break;
    }
    if (lastError_.isEmpty()) lastError_ = QString("disconnected: %1").arg(options_.port);
    return false;
}

void SerialCrawlerEnvironment::lose(const std::string& what) {
    lastError_ = QString("%1: %2").arg(options_.port, QString::fromStdString(what));
    dropConnection();
    lastAttemptMs_ = nowMs();
}

QString SerialCrawlerEnvironment::name() const {
    if (options_.port.isEmpty()) return QStringLiteral("Serial crawler (no port)");
    return QString("Serial crawler on %1%2").arg(options_.port, link_ ? QString() : QString(" (disconnected)"));
}

core::StateId SerialCrawlerEnvironment::reset() {
    // The interface has no way to fail here: a lost link shows at the next step, which tries again.
    if (!ensureConnected()) return 0;
    try {
        if (link_->status().mode & 1) link_->simple(proto::MessageType::StopWalking);
        const proto::StatusInfo s = link_->status();  // after the last on-board move has ended
        lastError_.clear();
        releaseForRunner();
        return s.state < stateCount() ? static_cast<core::StateId>(s.state) : 0;
    } catch (const robot::LinkError& e) {
        lose(e.what());
        return 0;
    }
}

core::ActionMask SerialCrawlerEnvironment::availableActions(core::StateId state) const {
    if (state < 0 || state >= stateCount()) return 0;
    const int row = state / cols_, col = state % cols_;
    core::ActionMask mask = 0;
    for (int a = 0; a < core::kActionCount; ++a) {
        const int r = row + core::actionRowDelta(a), c = col + core::actionColDelta(a);
        if (r >= 0 && r < rows_ && c >= 0 && c < cols_) mask |= core::actionBit(a);
    }
    return mask;
}

StepResult SerialCrawlerEnvironment::step(core::StateId state, int action) {
    StepResult result;
    if (action < 0 || action >= core::kActionCount || !core::hasAction(availableActions(state), action)) return result;
    if (!ensureConnected()) throw std::runtime_error(lastError_.toStdString());
    // A Busy robot (still finishing a move) is asked again by the link itself (docs/protocol.md, "Reliability").
    try {
        const proto::StepReport r = link_->remoteStep(static_cast<uint8_t>(action));
        lastError_.clear();
        result.next = r.nextState < stateCount() ? static_cast<core::StateId>(r.nextState) : core::kNoState;
        result.reward = static_cast<core::Value>(r.reward);
        return result;
    } catch (const robot::LinkError& e) {
        if (e.kind == robot::LinkError::Kind::Disconnected)
            lose(e.what());
        else
            lastError_ = QString("%1: %2").arg(options_.port, QString::fromStdString(e.what()));
        throw std::runtime_error(lastError_.toStdString());
    }
}

robot::LinkStats SerialCrawlerEnvironment::stats() const {
    robot::LinkStats s = previous_;
    if (link_) add(s, link_->stats());
    return s;
}

}  // namespace crawlerlab
