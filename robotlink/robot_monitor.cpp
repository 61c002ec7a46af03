// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robotlink/robot_monitor.h"

#include <algorithm>
#include <cmath>

#include "core/protocol/messages.h"
#include "core/protocol/wire.h"
#include "robotlink/serial_transport.h"
#include "robotlink/table_json.h"

namespace crawlerlab::robot {

namespace {
// What a NAK's code means, for a teacher rather than a protocol reader (the link's own words name the code).
QString refusalReason(uint8_t code) {
    switch (static_cast<proto::ErrorCode>(code)) {
    case proto::ErrorCode::OutOfRange: return RobotMonitor::tr("a value out of its range (OutOfRange)");
    case proto::ErrorCode::Busy: return RobotMonitor::tr("it is busy, e.g. walking on its own (Busy)");
    case proto::ErrorCode::Unsupported: return RobotMonitor::tr("its firmware cannot do that (Unsupported)");
    case proto::ErrorCode::BadVersion: return RobotMonitor::tr("another protocol version (BadVersion)");
    default: return QString::fromStdString(errorName(code));
    }
}
}  // namespace

QString RobotMonitor::describe(const LinkError& e) {
    switch (e.kind) {
    case LinkError::Kind::Disconnected:
        switch (e.code) {
        case LinkError::NoAnswer: return tr("disconnected: no answer after %1 attempts").arg(e.detail);
        case LinkError::NoAnswerToReads: return tr("disconnected: no answer to %1 table reads").arg(e.detail);
        default: return tr("disconnected: the serial port went away");
        }
    case LinkError::Kind::Nak:
        if (e.code == static_cast<uint8_t>(proto::ErrorCode::ServoFault)) break;  // the servo's own words
        return tr("the robot refused: %1").arg(refusalReason(e.code));
    case LinkError::Kind::Protocol: break;  // a host or firmware bug: the link's exact words for the report
    }
    return QString::fromStdString(e.what());
}

/** What lives on the link's thread: the port and the link over it. Only that thread touches it. */
struct RobotMonitor::Worker {
    std::unique_ptr<SerialTransport> transport;
    std::unique_ptr<RobotLink> link;
    void close() {
        link.reset();
        if (transport) transport->close();
        transport.reset();
    }
};

RobotMonitor::RobotMonitor(QObject* parent) : QObject(parent), worker_(std::make_shared<Worker>()) {
    context_ = new QObject;
    context_->moveToThread(&thread_);
    thread_.setObjectName(QStringLiteral("robot link"));
    thread_.start();
}

RobotMonitor::~RobotMonitor() {
    // The port is closed on its own thread, then the thread ends; a command still running finishes first.
    QMetaObject::invokeMethod(
        context_,
        [worker = worker_] {
            worker->close();
            QThread::currentThread()->quit();
        },
        Qt::QueuedConnection);
    thread_.wait();
    delete context_;
}

void RobotMonitor::post(const QString& what, std::function<void(RobotLink&)> job, std::function<void()> done) {
    ++pending_;
    QMetaObject::invokeMethod(
        context_,
        [this, worker = worker_, what, job = std::move(job), done = std::move(done)] {
            QString error;
            bool lost = false;
            LinkStats stats;
            if (!worker->link) {
                error = tr("not connected");
            } else {
                try {
                    job(*worker->link);
                } catch (const LinkError& e) {
                    error = describe(e);
                    lost = e.kind == LinkError::Kind::Disconnected;
                    // Which sign of a lost port the transport saw (an error of the port, or the descriptor's
                    // hang-up): a robot that is still there but was given up names the cause this way.
                    if (lost && worker->transport && !worker->transport->error().isEmpty())
                        error += QStringLiteral(" (%1)").arg(worker->transport->error());
                } catch (const std::exception& e) {
                    error = QString::fromStdString(e.what());
                }
                stats = worker->link->stats();
                if (lost) worker->close();
            }
            QMetaObject::invokeMethod(
                this, [this, stats, lost, error, done, what] { finish(stats, lost, error, done, what); },
                Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

void RobotMonitor::finish(const LinkStats& stats, bool lost, const QString& error, const std::function<void()>& done,
                          const QString& what) {
    --pending_;
    if (connected_) {
        stats_ = stats;
        emit statsUpdated();
    }
    if (!error.isEmpty()) {
        if (lost && connected_) {
            connected_ = false;
            emit connectionChanged(false);
        }
        emit commandFailed(tr("%1 failed: %2").arg(what, error));
        return;
    }
    if (done) done();
}

void RobotMonitor::connectTo(const QString& port, int baud) {
    ++pending_;
    auto hello = std::make_shared<proto::HelloInfo>();
    QMetaObject::invokeMethod(
        context_,
        [this, worker = worker_, port, baud, hello] {
            worker->close();
            QString error;
            LinkStats stats;
            auto transport = std::make_unique<SerialTransport>();
            if (!transport->open(port, baud)) {
                error = transport->error();
            } else {
                auto link = std::make_unique<RobotLink>(*transport);
                try {
                    *hello = link->hello();
                    stats = link->stats();
                    worker->transport = std::move(transport);
                    worker->link = std::move(link);
                } catch (const LinkError& e) {
                    error = describe(e);
                } catch (const std::exception& e) {
                    error = QString::fromStdString(e.what());
                }
            }
            QMetaObject::invokeMethod(
                this,
                [this, hello, stats, error] {
                    --pending_;
                    if (!error.isEmpty()) {
                        emit commandFailed(tr("Connecting failed: %1").arg(error));
                        return;
                    }
                    info_ = *hello;
                    stats_ = stats;
                    hasStatus_ = false;
                    servoStatus_ = ServoStatus();
                    connected_ = true;
                    emit connectionChanged(true);
                    emit statsUpdated();
                    refresh();
                },
                Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

void RobotMonitor::disconnectFrom() {
    QMetaObject::invokeMethod(
        context_, [worker = worker_] { worker->close(); }, Qt::QueuedConnection);
    if (connected_) {
        connected_ = false;
        emit connectionChanged(false);
    }
}

void RobotMonitor::simpleCommand(proto::MessageType type, const QString& what, const QString& done, bool refreshAfter) {
    post(
        what, [type](RobotLink& l) { l.simple(type); },
        [this, done, refreshAfter] {
            emit commandDone(done);
            if (refreshAfter)
                refresh();
            else
                readCounter();
        });
}

void RobotMonitor::startWalking() {
    simpleCommand(proto::MessageType::StartWalking, tr("Start walking"), tr("Walking started"), true);
}

void RobotMonitor::stopWalking() {
    simpleCommand(proto::MessageType::StopWalking, tr("Stop walking"), tr("Walking stopped"), true);
}

void RobotMonitor::resetCounter() {
    simpleCommand(proto::MessageType::ResetCounter, tr("Reset counter"), tr("Counter reset"), false);
}

void RobotMonitor::resetLearning() {
    simpleCommand(proto::MessageType::ResetLearning, tr("Reset learning"), tr("Learning reset: R and V cleared"), true);
}

void RobotMonitor::saveToEeprom() {
    simpleCommand(proto::MessageType::SaveToEeprom, tr("Save to EEPROM"), tr("Saved in the robot's EEPROM"), false);
}

void RobotMonitor::readCounter() {
    auto value = std::make_shared<int32_t>(0);
    post(
        tr("Read counter"), [value](RobotLink& l) { *value = l.readCounter(); },
        [this, value] {
            counter_ = *value;
            ++counterReads_;
            emit counterUpdated(counter_);
        });
}

void RobotMonitor::refresh() {
    auto status = std::make_shared<proto::StatusInfo>();
    post(
        tr("Status"), [status](RobotLink& l) { *status = l.status(); },
        [this, status] {
            status_ = *status;
            hasStatus_ = true;
            emit statusUpdated();
        });
    readCounter();
    if (hasServoBus()) readServos();
}

void RobotMonitor::readServos() {
    auto servos = std::make_shared<ServoStatus>();
    post(
        tr("Servo status"), [servos](RobotLink& l) { *servos = l.servoStatus(); },
        [this, servos] {
            servoStatus_ = *servos;
            emit servosUpdated();
        });
}

void RobotMonitor::downloadTables() {
    auto r = std::make_shared<std::vector<uint8_t>>();
    auto v = std::make_shared<std::vector<uint8_t>>();
    post(
        tr("Download"),
        [r, v](RobotLink& l) {
            *r = l.readTable(proto::TableId::Rewards);
            *v = l.readTable(proto::TableId::Values);
        },
        [this, r, v] {
            rewards_.clear();
            values_.clear();
            for (size_t i = 0; i + 1 < r->size(); i += 2) rewards_.push_back(proto::readI16(&(*r)[i]));
            for (size_t i = 0; i + 3 < v->size(); i += 4) values_.push_back(proto::readI32(&(*v)[i]) / 65536.0);
            emit commandDone(tr("R and V downloaded"));
            emit tablesDownloaded();
        });
}

void RobotMonitor::uploadTables(const std::vector<int16_t>& rewards, const std::vector<double>& values) {
    std::vector<uint8_t> r(rewards.size() * 2), v(values.size() * 4);
    for (size_t i = 0; i < rewards.size(); ++i) proto::writeU16(&r[i * 2], static_cast<uint16_t>(rewards[i]));
    for (size_t i = 0; i < values.size(); ++i) {
        // A value the robot cannot hold is refused, never wrapped into another one.
        const std::optional<int32_t> q16 = valueToQ16(values[i]);
        if (!q16) {
            emit commandFailed(
                tr("Upload failed: V of state %1 is %2, outside what the robot holds (-32768 to 32767.99998)")
                    .arg(i)
                    .arg(values[i]));
            return;
        }
        proto::writeU32(&v[i * 4], static_cast<uint32_t>(*q16));
    }
    post(
        tr("Upload"),
        [r, v](RobotLink& l) {
            if (!r.empty()) l.writeTable(proto::TableId::Rewards, r);
            if (!v.empty()) l.writeTable(proto::TableId::Values, v);
        },
        [this] { emit commandDone(tr("Tables uploaded")); });
}

void RobotMonitor::setParameter(proto::MessageType type, double value, const QString& what, const QString& done) {
    QString why;
    const std::optional<uint16_t> q15 = parameterToQ15(value, &why);
    if (!q15) {
        emit commandFailed(tr("%1 failed: %2").arg(what, why));
        return;
    }
    post(
        what, [type, q = *q15](RobotLink& l) { l.setParameter(type, q); },
        [this, done] {
            emit commandDone(done);
            refresh();
        });
}

void RobotMonitor::setGamma(double gamma) {
    setParameter(proto::MessageType::SetGamma, gamma, tr("Set γ"), tr("γ set"));
}

void RobotMonitor::setEpsilon(double epsilon) {
    setParameter(proto::MessageType::SetEpsilon, epsilon, tr("Set ε"), tr("ε set"));
}

void RobotMonitor::setAlpha(double alpha) {
    setParameter(proto::MessageType::SetAlpha, alpha, tr("Set α"), tr("α set"));
}

void RobotMonitor::setAlgorithm(proto::Algorithm algorithm) {
    post(
        tr("Set algorithm"), [algorithm](RobotLink& l) { l.setAlgorithm(algorithm); },
        [this] {
            emit commandDone(tr("Algorithm set"));
            refresh();
        });
}

void RobotMonitor::setExploration(proto::Exploration rule) {
    post(
        tr("Set exploration"), [rule](RobotLink& l) { l.setExploration(rule); },
        [this] {
            emit commandDone(tr("Exploration set"));
            refresh();
        });
}

void RobotMonitor::setSeed(uint32_t seed) {
    post(
        tr("Set seed"), [seed](RobotLink& l) { l.setSeed(seed); }, [this] { emit commandDone(tr("Seed set")); });
}

void RobotMonitor::setTelemetry(bool enabled) {
    post(
        enabled ? tr("Telemetry on") : tr("Telemetry off"), [enabled](RobotLink& l) { l.setTelemetry(enabled); },
        [this, enabled] {
            emit commandDone(enabled ? tr("Telemetry on") : tr("Telemetry off"));
            refresh();
        });
}

void RobotMonitor::pollTelemetry() {
    // A short wait per frame: the robot sends one per step (~40 per second on the virtual crawler at full
    // speed), so a poll every quarter second drains them while leaving the link free for commands.
    constexpr int kWaitMs = 30;
    constexpr size_t kMaxPerPoll = 400;
    auto steps = std::make_shared<std::vector<proto::StepReport>>();
    auto faults = std::make_shared<std::vector<ServoStatus>>();
    post(
        tr("Telemetry"),
        [steps, faults](RobotLink& l) {
            proto::StepReport report;
            while (steps->size() < kMaxPerPoll && l.nextTelemetry(report, kWaitMs)) steps->push_back(report);
            // The robot sends its fault reports between the steps' telemetry; the link keeps them apart.
            for (ServoStatus fault; l.nextServoFault(fault);) faults->push_back(fault);
        },
        [this, steps, faults] {
            for (const ServoStatus& fault : *faults) {
                servoStatus_ = fault;
                emit servosUpdated();
                emit servoFaultReported();
            }
            if (steps->empty()) return;
            counter_ = steps->back().counter;
            status_.steps = steps->back().step + 1;  // the status line follows the robot between refreshes
            status_.state = steps->back().nextState;
            emit telemetryReceived(*steps);
        });
}

}  // namespace crawlerlab::robot
