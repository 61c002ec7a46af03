// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `crawlerlab-cli robot flash` end to end: Debian's avrdude (-c arduino) writes the build's image through the
// STK500v1 programmer that crawlerlab-vcrawler answers on a second pseudo-terminal into a blank simulated MCU,
// which then runs it: its Hello names the flashed image's grid and version. A worn flash cell fails avrdude's
// verify and a lab image on the prototype's chip fails its signature check, each with avrdude's own words.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>

#include "tests/cli/cli_runner.h"

namespace crawlerlab::testing {
namespace {

/** crawlerlab-vcrawler with a programmer line; both ports exist when start() returns true. */
struct ProgrammableCrawler {
    QTemporaryDir dir;
    QString port = dir.filePath("robot"), programmer = dir.filePath("isp");
    QProcess process;
    bool start(const QStringList& extra) {
        process.setProcessChannelMode(QProcess::SeparateChannels);
        process.start(CRAWLERLAB_VCRAWLER,
                      QStringList{"--pty", port, "--programmer-pty", programmer, "--speed", "max"} + extra);
        QElapsedTimer t;
        t.start();
        while (!(QFileInfo::exists(port) && QFileInfo::exists(programmer)) && t.elapsed() < 20000 &&
               process.state() != QProcess::NotRunning)
            QThread::msleep(10);
        return QFileInfo::exists(programmer);
    }
    QString log() {
        process.terminate();
        process.waitForFinished(10000);
        return QString::fromUtf8(process.readAllStandardError());
    }
    ~ProgrammableCrawler() {
        if (process.state() != QProcess::NotRunning) {
            process.kill();
            process.waitForFinished(10000);
        }
    }
};

CliResult hello(const QString& port, const QString& timeoutMs = "400") {
    return runCli({"robot", "--port", port, "--timeout", timeoutMs, "--retries", "1", "--json", "hello"});
}

QString firmwareVersion() {
    QFile config(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/firmware/app/config.h"));
    EXPECT_TRUE(config.open(QIODevice::ReadOnly));
    const QRegularExpressionMatch m =
        QRegularExpression(R"(kFirmwareMajor = (\d+), kFirmwareMinor = (\d+), kFirmwarePatch = (\d+);)")
            .match(QString::fromUtf8(config.readAll()));
    EXPECT_TRUE(m.hasMatch());
    return m.captured(1) + "." + m.captured(2) + "." + m.captured(3);
}

TEST(RobotFlash, ABlankVirtualRobotRunsTheImageAvrdudeFlashedIntoIt) {
    ProgrammableCrawler crawler;
    ASSERT_TRUE(crawler.start({"--blank"})) << crawler.log().toStdString();
    // A blank chip runs nothing: nobody answers on the radio.
    EXPECT_EQ(hello(crawler.port, "200").exitCode, 1);
    // The 10x10 image, so that the Hello tells the flashed one from the 5x5 the robot would run by default.
    const CliResult r =
        runCli({"robot", "flash", "--programmer", "arduino", "--port", crawler.programmer, "--grid", "10x10"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString() << crawler.log().toStdString();
    EXPECT_TRUE(r.out.contains("crawlerlab-firmware-10x10.hex into the prototype robot's m32 (avrdude -c arduino"))
        << r.out.toStdString();
    const CliResult h = hello(crawler.port, "1000");
    ASSERT_EQ(h.exitCode, 0) << h.err.toStdString() << crawler.log().toStdString();
    EXPECT_EQ(h.json()["rows"].toInt(), 10);
    EXPECT_EQ(h.json()["cols"].toInt(), 10);
    EXPECT_EQ(h.json()["firmware"].toString(), firmwareVersion());
    // The fuses avrdude wrote (and read back) are the prototype's: 16 MHz crystal, JTAG off.
    const QString log = crawler.log();
    EXPECT_TRUE(log.contains("fuses low 0xff high 0xc9")) << log.toStdString();
    const qint64 imageBytes = QFileInfo(QStringLiteral(CRAWLERLAB_FIRMWARE_10X10_HEX)).size();
    EXPECT_TRUE(log.contains(QRegularExpression("wrote [1-9][0-9]+ bytes of flash"))) << log.toStdString();
    EXPECT_GT(imageBytes, 0);
}

TEST(RobotFlash, AWornFlashCellFailsTheVerifyWithAvrdudesMessage) {
    ProgrammableCrawler crawler;
    ASSERT_TRUE(crawler.start({"--blank", "--worn-flash"}));
    const CliResult r =
        runCli({"robot", "flash", "--programmer", "arduino", "--port", crawler.programmer, "--no-fuses"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.startsWith("crawlerlab-cli robot: avrdude -c arduino -p m32 -P " + crawler.programmer))
        << r.err.toStdString();
    // avrdude 7.1's words: the image's first byte (0x0c, of the reset vector's jmp) is not what the chip holds.
    EXPECT_TRUE(r.err.contains("device 0x00 != input 0x0c at addr 0x0000")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("avrdude error: verification mismatch")) << r.err.toStdString();
    // A pseudo-terminal has no modem lines: avrdude's complaint about them is left out as noise.
    EXPECT_FALSE(r.err.contains("TIOCMGET")) << r.err.toStdString();
    // The worn image crashes the MCU once it runs: simavr's report reaches a log file without its colour escapes.
    crawler.process.setReadChannel(QProcess::StandardError);
    QByteArray said;
    QElapsedTimer waited;
    waited.start();
    while (!said.contains("CORE: ***") && waited.elapsed() < 20000)
        if (crawler.process.waitForReadyRead(200)) said += crawler.process.readAllStandardError();
    EXPECT_TRUE(said.contains("CORE: ***")) << said.toStdString();
    EXPECT_FALSE(said.contains('\x1b')) << said.toStdString();
}

TEST(RobotFlash, TheLabImageOnThePrototypesChipFailsTheSignatureCheck) {
    ProgrammableCrawler crawler;
    ASSERT_TRUE(crawler.start({"--blank"}));
    const CliResult r = runCli(
        {"robot", "flash", "--programmer", "arduino", "--port", crawler.programmer, "--robot", "lab", "--no-fuses"});
    EXPECT_EQ(r.exitCode, 1);
    // The prototype's ATmega32 says 1E 95 02; the lab board's ATmega644P would say 1E 96 0A.
    EXPECT_TRUE(r.err.contains("-p m644p")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QRegularExpression("1E 96 0A", QRegularExpression::CaseInsensitiveOption)))
        << r.err.toStdString();
    // And the signature the chip gave, which says what it is.
    EXPECT_TRUE(
        r.err.contains(QRegularExpression("device signature = 0x1e9502", QRegularExpression::CaseInsensitiveOption)))
        << r.err.toStdString();
}

// A port that vanishes while avrdude writes (the programmer unplugged) stops avrdude at once with a message,
// instead of letting it retry the dead port for minutes.
TEST(RobotFlash, APortThatVanishesStopsAvrdudeAtOnce) {
    ProgrammableCrawler crawler;
    ASSERT_TRUE(crawler.start({}));  // a running robot, which says when the programmer takes its MCU
    QProcess flash;
    flash.start(
        QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
        {"robot", "flash", "--programmer", "arduino", "--port", crawler.programmer, "--grid", "10x10", "--no-fuses"});
    // Unplugged once avrdude has begun: the virtual programmer holds the MCU in reset.
    QByteArray log;
    QElapsedTimer t;
    t.start();
    while (!log.contains("programming: the MCU is held in reset") && t.elapsed() < 30000 &&
           flash.state() != QProcess::NotRunning) {
        crawler.process.waitForReadyRead(10);
        log += crawler.process.readAllStandardError();
    }
    ASSERT_TRUE(log.contains("held in reset")) << log.toStdString();
    crawler.process.terminate();  // it removes its ports as it ends
    ASSERT_TRUE(flash.waitForFinished(20000));
    const QString err = QString::fromUtf8(flash.readAllStandardError());
    EXPECT_EQ(flash.exitCode(), 1);
    EXPECT_TRUE(err.startsWith("crawlerlab-cli robot: the port " + crawler.programmer + " is gone (unplugged?)"))
        << err.toStdString();
}

// The image is checked against the robot's chip before avrdude runs; a stopped avrdude is reported as killed by a
// signal (here a stand-in avrdude on the PATH that kills itself), and the echoed command names the image in full.
TEST(RobotFlash, AnImageForAnotherChipIsRefusedAndASignalIsNamed) {
    const QString lab = QStringLiteral(CRAWLERLAB_FIRMWARE_LAB_HEX);
    CliResult r = runCli({"robot", "flash", "--programmer", "usbasp", "--image", lab});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.startsWith("crawlerlab-cli robot: " + lab +
                                 " is not an image for the prototype robot's ATmega32 (32 KB of flash, 21 interrupt "
                                 "vectors): it has "))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.endsWith(" bytes and 31 vectors, as the ATmega644P's; give --robot lab\n"))
        << r.err.toStdString();
    r = runCli(
        {"robot", "flash", "--programmer", "usbasp", "--robot", "lab", "--image", CRAWLERLAB_FIRMWARE_10X10_HEX});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("and 21 vectors, as the ATmega32's; give --robot prototype")) << r.err.toStdString();
    QTemporaryDir dir;
    r = runCli({"robot", "flash", "--programmer", "usbasp", "--image", dir.path()});
    EXPECT_EQ(r.err, "crawlerlab-cli robot: --image " + dir.path() + ": is a folder, not an image\n");
    QFile notHex(dir.filePath("x.hex"));
    ASSERT_TRUE(notHex.open(QIODevice::WriteOnly));
    notHex.write(":10000000ZZ\n");
    notHex.close();
    r = runCli({"robot", "flash", "--programmer", "usbasp", "--image", dir.filePath("x.hex")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("x.hex: line 1: not an Intel HEX record")) << r.err.toStdString();

    QFile fake(dir.filePath("avrdude"));
    ASSERT_TRUE(fake.open(QIODevice::WriteOnly));
    fake.write("#!/bin/sh\nkill -TERM $$\n");
    fake.close();
    fake.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    r = runCli({"robot", "flash", "--programmer", "usbasp", "--image", CRAWLERLAB_FIRMWARE_10X10_HEX, "--no-fuses"},
               {"PATH=" + dir.path()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(
        r.err.startsWith("crawlerlab-cli robot: avrdude -c usbasp -p m32 -U flash:w:" CRAWLERLAB_FIRMWARE_10X10_HEX
                         ":i was killed by signal 15"))
        << r.err.toStdString();
}

// A programmer that does not answer: avrdude -c arduino says so once a second for a minute (here a stand-in that
// says it for ever). Those lines are no sign of work, so the silence rule stops it, with its words.
TEST(RobotFlash, AProgrammerThatOnlySaysItDoesNotAnswerIsStopped) {
    QTemporaryDir dir;
    QFile fake(dir.filePath("avrdude"));
    ASSERT_TRUE(fake.open(QIODevice::WriteOnly));
    // avrdude 7.1's lines for each attempt on a pseudo-terminal (the robot's UART given as the programmer's port).
    fake.write(
        "#!/bin/sh\nwhile :; do\n"
        "  echo 'avrdude OS error: ioctl(\"TIOCMGET\"): Inappropriate ioctl for device' >&2\n"
        "  echo 'avrdude error: programmer is not responding' >&2\n"
        "  echo 'avrdude warning: attempt 1 of 10: not in sync: resp=0x00' >&2\n  sleep 1\ndone\n");
    fake.close();
    fake.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    const CliResult r =
        runCli({"robot", "flash", "--programmer", "arduino", "--image", CRAWLERLAB_FIRMWARE_10X10_HEX, "--no-fuses"},
               {"PATH=" + dir.path() + ":/usr/bin:/bin"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("avrdude has said nothing for 10 s (the programmer does not answer): it is stopped"))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("programmer is not responding")) << r.err.toStdString();
}

TEST(RobotFlash, MissingPiecesAreNamed) {
    // No programmer: a usage error; an image that is not there and a programmer avrdude does not know: failures.
    EXPECT_EQ(runCli({"robot", "flash"}).exitCode, 2);
    EXPECT_EQ(runCli({"robot", "flash", "--programmer", "usbasp", "--grid", "7x7"}).exitCode, 2);
    CliResult r = runCli({"robot", "flash", "--programmer", "usbasp", "--image", "/nonexistent/x.hex"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, "crawlerlab-cli robot: --image /nonexistent/x.hex: no such file\n");
    r = runCli({"robot", "flash", "--programmer", "no-such-programmer", "--port", "/nonexistent"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("avrdude error: cannot find programmer id no-such-programmer")) << r.err.toStdString();
    // avrdude's list of every programmer it knows is left out: only what went wrong.
    EXPECT_FALSE(r.err.contains("Valid programmers")) << r.err.toStdString();
    // Without avrdude on the PATH.
    r = runCli({"robot", "flash", "--programmer", "usbasp"}, {"PATH=/nonexistent"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err,
              "crawlerlab-cli robot: avrdude is not installed: it writes the image (apt-get install "
              "avrdude)\n");
}

}  // namespace
}  // namespace crawlerlab::testing
