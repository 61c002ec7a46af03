// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot as an environment ("remote mode", docs/robot.md): every step is a
// RemoteStep over the serial link, so the robot moves and measures the reward
// with its encoder, and the host's agent learns. There is no model: the
// robot's rewards are known only by trying (planners refuse it, Q-learning
// works). When the link is lost, step() throws a std::runtime_error whose text
// says "disconnected" (the runner stops and shows it); the next call tries to
// reconnect, a Hello at most every second, without a restart.
#include <QPointer>
#include <QString>
#include <QThread>
#include <memory>

#include "robotlink/robot_link.h"
#include "robotlink/serial_transport.h"
#include "sdk/plugin/environment.h"

namespace crawlerlab {

struct SerialCrawlerOptions {
    QString port;
    int baud = 19200;
    int retries = 5;
    int timeoutMs = 100;     ///< the link's base timeout (docs/protocol.md, "Reliability")
    int reconnectMs = 3000;  ///< how long a call keeps trying (a Hello every second) before it reports the loss
    int reconnectPeriodMs = 1000;
};

class SerialCrawlerEnvironment : public Environment {
public:
    explicit SerialCrawlerEnvironment(SerialCrawlerOptions options);
    ~SerialCrawlerEnvironment() override;

    /**
     * Opens the port, says Hello and closes it again (the first call opens it in its own thread); false with
     * "PORT: what failed" in `error`.
     */
    bool connect(QString* error);

    QString name() const override;
    int rows() const override { return rows_; }
    int cols() const override { return cols_; }
    /** Stops on-board walking and returns the robot's current state (GetStatus). */
    core::StateId reset() override;
    /** The grid's moves: none beyond a joint limit, as on the robot. */
    core::ActionMask availableActions(core::StateId state) const override;
    /** A RemoteStep; the reward is the encoder counts over the move. Throws on a lost link (see above). */
    StepResult step(core::StateId state, int action) override;
    void seed(uint32_t) override {}

    bool connected() const { return link_ != nullptr; }
    /** Why the last call failed ("disconnected: ..."); empty after a success. */
    QString lastError() const { return lastError_; }
    /** Successful reconnections since create(). */
    int reconnects() const { return reconnects_; }
    robot::LinkStats stats() const;

private:
    bool open(QString* error);
    /** Connected, or reconnected within options_.reconnectMs; false with lastError_ set. */
    bool ensureConnected();
    void lose(const std::string& what);
    /** Closes and destroys the link and its port, in the thread that opened them. */
    void dropConnection();
    /** In a thread with an event loop (a window's), which never steps: lets go of the port for the runner's. */
    void releaseForRunner();

    SerialCrawlerOptions options_;
    std::unique_ptr<robot::SerialTransport> transport_;
    std::unique_ptr<robot::RobotLink> link_;
    /// The thread the port was opened in (a QSerialPort stays in its thread); null once that thread has ended.
    QPointer<QThread> thread_;
    int rows_ = 0, cols_ = 0;
    QString lastError_;
    qint64 lastAttemptMs_ = -1;
    int reconnects_ = 0;
    bool checkedOnly_ = false;   ///< connect() checked the robot and closed its port again; no call opened it yet
    robot::LinkStats previous_;  ///< statistics of the links before the last reconnect
};

}  // namespace crawlerlab
