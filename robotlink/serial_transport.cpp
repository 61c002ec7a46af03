// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robotlink/serial_transport.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSerialPortInfo>

#ifdef Q_OS_UNIX
#include <poll.h>
#endif

namespace crawlerlab::robot {

namespace {
// Qt's reason in our own sentence, in the user's language (Qt's text stays in brackets for whoever looks further):
// Qt's translations do not reach every string of QSerialPort, and "Permission error while locking the device"
// does not say what to do.
QString reasonOf(const QSerialPort& port) {
    const QString qt = port.errorString();
    switch (port.error()) {
    case QSerialPort::PermissionError:
        return QCoreApplication::translate("SerialTransport",
                                           "another program uses the port, or this user may not open it (%1)")
            .arg(qt);
    case QSerialPort::DeviceNotFoundError:
        return QCoreApplication::translate("SerialTransport", "there is no such port (%1)").arg(qt);
    case QSerialPort::ResourceError:
        return QCoreApplication::translate("SerialTransport", "the device went away (%1)").arg(qt);
    default: return qt;
    }
}
}  // namespace

SerialTransport::SerialTransport() {
    clock_.start();
}

bool SerialTransport::open(const QString& port, int baudRate) {
    close();
    // A path is opened as it is (QSerialPort takes "/dev/pts/3" or a symlink to it); a bare name is looked up
    // the way QSerialPortInfo lists it. A symlink is resolved so that the port keeps working when it is removed.
    const QFileInfo file(port);
    port_.setPortName(port.contains('/') && file.exists() ? file.canonicalFilePath() : port);
    baud_ = baudRate;
    if (!port_.open(QIODevice::ReadWrite)) {
        // In the user's language (QSerialPort's own reason too, from Qt's translations): the panel shows it.
        error_ = QCoreApplication::translate("SerialTransport", "cannot open %1: %2").arg(port, reasonOf(port_));
        return false;
    }
    // Settings after open: QSerialPort applies them to the open descriptor (a pseudo-terminal accepts any rate).
    port_.setBaudRate(baudRate);
    port_.setDataBits(QSerialPort::Data8);
    port_.setParity(QSerialPort::NoParity);
    port_.setStopBits(QSerialPort::OneStop);
    port_.setFlowControl(QSerialPort::NoFlowControl);
    port_.clear();  // bytes from before this session belong to nobody
    error_.clear();
    return true;
}

void SerialTransport::close() {
    if (port_.isOpen()) port_.close();
}

bool SerialTransport::lost() {
    // ResourceError: the device vanished (USB unplugged, or the pseudo-terminal's master closed).
    const auto e = port_.error();
    if (!port_.isOpen() || e == QSerialPort::ResourceError || e == QSerialPort::PermissionError ||
        e == QSerialPort::DeviceNotFoundError) {
        if (error_.isEmpty()) error_ = reasonOf(port_);
        return true;
    }
#ifdef Q_OS_UNIX
    // A pseudo-terminal whose other end closed (the virtual crawler quit) only hangs up; QSerialPort keeps
    // reporting timeouts, so ask the descriptor.
    pollfd p{static_cast<int>(port_.handle()), POLLIN, 0};
    if (::poll(&p, 1, 0) == 1 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) {
        error_ = QCoreApplication::translate("SerialTransport", "the other end hung up");
        return true;
    }
#endif
    return false;
}

bool SerialTransport::write(const uint8_t* data, size_t length) {
    if (lost()) return false;
    if (port_.write(reinterpret_cast<const char*>(data), static_cast<qint64>(length)) != static_cast<qint64>(length))
        return !lost();
    // Push the bytes out now: a stop-and-wait command is useless while it sits in Qt's buffer.
    while (port_.bytesToWrite() > 0)
        if (!port_.waitForBytesWritten(1000)) return !lost();
    return !lost();
}

bool SerialTransport::read(std::vector<uint8_t>& out, int timeoutMs) {
    if (lost()) return false;
    if (port_.bytesAvailable() == 0 && !port_.waitForReadyRead(timeoutMs)) {
        if (port_.error() == QSerialPort::TimeoutError) port_.clearError();
        return !lost();
    }
    const QByteArray bytes = port_.readAll();
    out.insert(out.end(), bytes.begin(), bytes.end());
    return !lost() || !bytes.isEmpty();
}

QStringList SerialTransport::availablePorts() {
    QStringList names;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
        names << (info.description().isEmpty() ? info.portName()
                                               : QString("%1 (%2)").arg(info.portName(), info.description()));
    return names;
}

}  // namespace crawlerlab::robot
