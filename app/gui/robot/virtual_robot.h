// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot panel's "Start virtual robot": the bundled crawlerlab-vcrawler (the robot's firmware in simavr on
// the simulated crawler) started on a pseudo-terminal of its own, in a private temporary folder, so two windows
// never share one. started(port) comes once the terminal is there; stop() ends the process (it removes its
// link), and so does the destructor, so quitting the window never leaves a virtual robot behind.
#include <QObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <memory>

namespace crawlerlab::gui {

class VirtualRobot : public QObject {
    Q_OBJECT

public:
    enum class Speed { RealTime, Fast };

    explicit VirtualRobot(QObject* parent = nullptr);
    ~VirtualRobot() override;

    /**
     * Where crawlerlab-vcrawler is: $CRAWLERLAB_VCRAWLER, next to this program (installed, or the build tree's
     * bin/), or the build tree the GUI was built in; empty when none is found.
     */
    static QString executable();

    /** Starts it on `surface` (carpet, table, snow); false with the reason when it cannot even start. */
    bool start(const QString& surface, Speed speed, QString* error);
    void stop();
    bool isRunning() const;
    /** The pseudo-terminal to connect to; empty until started(). */
    QString port() const { return ready_ ? port_ : QString(); }
    qint64 processId() const { return process_.processId(); }

signals:
    /** The terminal `port` exists: connect to it. */
    void started(const QString& port);
    /** It could not start, or ended without stop() (`why` says how). */
    void failed(const QString& why);

private:
    void onFinished(int exitCode, QProcess::ExitStatus status);

    QProcess process_;
    std::unique_ptr<QTemporaryDir> folder_;
    QString port_;
    QTimer waitForPort_;
    int waited_ = 0;
    bool ready_ = false;
    bool stopping_ = false;
};

}  // namespace crawlerlab::gui
