// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot link for the GUI's monitor mode: a RobotLink over a serial port
// (or pseudo-terminal) on a worker thread of its own. Every command is queued
// there and its result comes back as a signal, so a slow radio, retries or a
// vanished robot never block the window. The latest hello, status, counter,
// tables and link statistics are kept here for the panel to show; telemetry
// frames (one per step the robot learns) are collected by pollTelemetry().
#include <QObject>
#include <QString>
#include <QThread>
#include <functional>
#include <memory>
#include <vector>

#include "robotlink/robot_link.h"

namespace crawlerlab::robot {

class RobotMonitor : public QObject {
    Q_OBJECT

public:
    explicit RobotMonitor(QObject* parent = nullptr);
    ~RobotMonitor() override;

    /** Opens `port` at `baud` and says hello; connectionChanged(true) or commandFailed() follows. */
    void connectTo(const QString& port, int baud);
    void disconnectFrom();

    void startWalking();
    void stopWalking();
    void resetCounter();
    /** Clears the robot's learned R and V (or Q) and its step count. */
    void resetLearning();
    /** Stores the robot's tables and parameters in its EEPROM, so they survive switching it off. */
    void saveToEeprom();
    void readCounter();
    /** Status and counter: what the panel's timer asks every two seconds. */
    void refresh();
    /** R and V; tablesDownloaded() follows. */
    void downloadTables();
    /** Writes R (encoder counts, states*4) and V (states); an empty vector is not written. */
    void uploadTables(const std::vector<int16_t>& rewards, const std::vector<double>& values);
    void setGamma(double gamma);
    void setEpsilon(double epsilon);
    /** Q-learning's learning rate. */
    void setAlpha(double alpha);
    void setAlgorithm(proto::Algorithm algorithm);
    /** The robot's exploration rule (the counter rule needs CapExploration; without it the robot NAKs). */
    void setExploration(proto::Exploration rule);
    /** The seed of the robot's exploration random numbers. */
    void setSeed(uint32_t seed);
    /** Asks the robot to send (or stop sending) a telemetry frame after every step. */
    void setTelemetry(bool enabled);
    /**
     * Collects the telemetry frames that arrived; telemetryReceived() follows if there were any, and
     * servoFaultReported() for each fault report of the lab robot among them.
     */
    void pollTelemetry();
    /** The lab robot's servos (GetServoStatus); servosUpdated() follows. refresh() asks too, on such a robot. */
    void readServos();

    bool isConnected() const { return connected_; }
    /** Commands queued or running on the link's thread. */
    int pending() const { return pending_; }
    const proto::HelloInfo& info() const { return info_; }
    const proto::StatusInfo& status() const { return status_; }
    bool hasStatus() const { return hasStatus_; }
    int32_t counter() const { return counter_; }
    long long counterReads() const { return counterReads_; }
    const LinkStats& stats() const { return stats_; }
    /** Whether the robot reports its servos (the lab robot's AX-12 bus: the Hello's CapServoBus). */
    bool hasServoBus() const { return connected_ && (info_.capabilities & proto::CapServoBus) != 0; }
    /** The servos as last read or reported; empty before the first read. */
    const ServoStatus& servoStatus() const { return servoStatus_; }
    /** The last download: R in encoder counts (states*4) and V (states), empty before the first. */
    const std::vector<int16_t>& rewards() const { return rewards_; }
    const std::vector<double>& values() const { return values_; }

    /** A link error in the user's language: RobotLink's words are the CLI's, English, in a log. */
    static QString describe(const LinkError& e);

signals:
    void connectionChanged(bool connected);
    void statusUpdated();
    void counterUpdated(int counter);
    void tablesDownloaded();
    void statsUpdated();
    /** The robot's steps since the last poll, oldest first. */
    void telemetryReceived(const std::vector<proto::StepReport>& steps);
    void servosUpdated();
    /** The lab robot stopped a move because of a servo: servoStatus() holds its report (the last fault). */
    void servoFaultReported();
    /** A command completed ("Walking started", ...). */
    void commandDone(const QString& message);
    void commandFailed(const QString& message);

private:
    struct Worker;
    /** A command the robot answers with an empty ACK; `refreshAfter` asks for status and counter then. */
    void simpleCommand(proto::MessageType type, const QString& what, const QString& done, bool refreshAfter);
    void setParameter(proto::MessageType type, double value, const QString& what, const QString& done);
    /** Runs `job` on the link's thread with the open link; `done` runs on this object's thread afterwards. */
    void post(const QString& what, std::function<void(RobotLink&)> job, std::function<void()> done = {});
    void finish(const LinkStats& stats, bool lost, const QString& error, const std::function<void()>& done,
                const QString& what);

    QThread thread_;
    QObject* context_ = nullptr;  ///< lives on thread_: the queued jobs run in its thread
    std::shared_ptr<Worker> worker_;
    bool connected_ = false;
    int pending_ = 0;
    proto::HelloInfo info_{};
    proto::StatusInfo status_{};
    bool hasStatus_ = false;
    int32_t counter_ = 0;
    long long counterReads_ = 0;
    LinkStats stats_;
    std::vector<int16_t> rewards_;
    std::vector<double> values_;
    ServoStatus servoStatus_;
};

}  // namespace crawlerlab::robot
