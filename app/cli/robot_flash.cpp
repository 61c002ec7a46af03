// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// `crawlerlab-cli robot flash`: the robot's firmware image into its MCU through an in-system programmer, by
// Debian's avrdude, with the part and the fuses of that robot (docs/hardware.md says why those fuses).
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <cstring>

#include "arguments.h"
#include "commands.h"
#include "flash_image.h"

namespace crawlerlab::cli {

namespace {

const char* const kFlashUsage =
    "robot flash --programmer ID [--port P] [--robot prototype|lab] [--grid 5x5|10x10] [--image FILE.hex]\n"
    "[--no-fuses], ID an avrdude programmer: usbasp, avrisp2, arduino, stk500v1, ... (avrdude -c ?)";

struct RobotBoard {
    const char* name;
    const char* part;   ///< avrdude's part id
    const char* chip;   ///< the MCU's name, as messages say it
    int flashBytes;     ///< the MCU's flash
    int vectors;        ///< its interrupt vector table's entries (datasheet, "Interrupts")
    const char* image;  ///< the firmware image's base name, 5x5
    const char* fuses;  ///< avrdude -U operations for the fuses
};

// The prototype's ATmega32 and the lab board's ATmega644P, both on a 16 MHz crystal with JTAG off.
const RobotBoard kBoards[] = {
    {"prototype", "m32", "ATmega32", 32 * 1024, 21, "crawlerlab-firmware", "lfuse:w:0xff:m hfuse:w:0xc9:m"},
    {"lab", "m644p", "ATmega644P", 64 * 1024, 31, "crawlerlab-firmware-lab",
     "lfuse:w:0xff:m hfuse:w:0xd1:m efuse:w:0xfd:m"},
};

// A programmer that says nothing this long while it writes (its progress bars print every few hundred bytes)
// is stuck: avrdude retries a vanished port without end. Its complaints that the programmer does not answer are
// no word of work (saysMoreThanNoAnswer): avrdude -c arduino repeats them for a minute before it gives up.
const int kSilenceMs = 10 * 1000;
// Writing and verifying 64 KiB over a slow ISP takes a minute at most.
const int kLimitMs = 5 * 60 * 1000;
const int kProgressEveryMs = 10 * 1000;

/** Refuses an image that is not for `board`'s chip: too large for its flash, or with another MCU's vector table. */
void checkImageFits(const QString& image, const RobotBoard& board) {
    QString reason;
    const std::optional<QByteArray> flash = readIntelHex(image, &reason);
    if (!flash) throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "--image %1: %2").arg(image, reason));
    const int vectors = avrVectorCount(*flash);
    const RobotBoard* other = nullptr;
    for (const RobotBoard& b : kBoards)
        if (&b != &board && (vectors == b.vectors || (b.vectors > board.vectors && vectors >= b.vectors))) other = &b;
    if (flash->size() > board.flashBytes || vectors < board.vectors || other)
        throw RunFailure(
            QCoreApplication::translate("CrawlerLabCli",
                                        "%1 is not an image for the %2 robot's %3 (%4 KB of flash, %5 interrupt "
                                        "vectors): it has %6 bytes and %7 vectors%8")
                .arg(image, QLatin1String(board.name), QLatin1String(board.chip))
                .arg(board.flashBytes / 1024)
                .arg(board.vectors)
                .arg(flash->size())
                .arg(vectors)
                .arg(other ? QCoreApplication::translate("CrawlerLabCli", ", as the %1's; give --robot %2")
                                 .arg(QLatin1String(other->chip), QLatin1String(other->name))
                           : QString()));
}

/**
 * The image `name`.hex: the installed one beside the program (bin/ -> CRAWLERLAB_BINDIR_TO_FIRMWAREDIR), as the
 * virtual crawler finds its own; else the one of the build this program comes from. Empty when neither exists.
 */
QString findImage(const QString& name) {
    QStringList candidates;
    candidates << QDir(QCoreApplication::applicationDirPath())
                      .filePath(QStringLiteral(CRAWLERLAB_BINDIR_TO_FIRMWAREDIR "/") + name + ".hex");
#ifdef CRAWLERLAB_BUILD_FIRMWARE_DIR
    candidates << QStringLiteral(CRAWLERLAB_BUILD_FIRMWARE_DIR "/") + name + "/" + name + ".hex";
#endif
    for (const QString& c : candidates)
        if (QFileInfo(c).isFile()) return QFileInfo(c).canonicalFilePath();
    return QString();
}

/**
 * Whether `part` of avrdude's output has more than the lines of a programmer that does not answer: "programmer
 * is not responding", "not in sync" and the modem-line complaint of its reset toggle.
 */
bool saysMoreThanNoAnswer(const QByteArray& part) {
    for (const QByteArray& line : part.split('\n')) {
        const QByteArray words = line.trimmed();
        // With each attempt it also toggles the reset line, which a pseudo-terminal lacks ("ioctl("TIOCMGET")").
        if (!words.isEmpty() && !words.contains("not responding") && !words.contains("not in sync") &&
            !words.contains("TIOCM"))
            return true;
    }
    return false;
}

/** The last lines avrdude wrote that say what went wrong (it reports on stderr, with its progress bars). */
QString avrdudeError(const QString& output) {
    QStringList lines;
    for (QString line : output.split(QLatin1Char('\n'))) {
        line = line.trimmed();
        // Its complaint that a port has no DTR/RTS lines (a pseudo-terminal, a bare UART adapter) is no failure.
        if (line.contains(QLatin1String("TIOCM"))) continue;
        if (line.contains(QLatin1String("error")) || line.contains(QLatin1String("mismatch")) ||
            line.contains(QLatin1String("expected signature")) || line.contains(QLatin1String("not responding")) ||
            line.contains(QLatin1String("can't open")) || line.contains(QLatin1String("cannot open")) ||
            line.contains(QLatin1String("not found")) || line.contains(QLatin1String("Double check")) ||
            line.contains(QLatin1String("signature")))
            lines << line;
    }
    if (lines.isEmpty()) {
        const QStringList all = output.trimmed().split(QLatin1Char('\n'));
        lines = all.mid(std::max<qsizetype>(0, all.size() - 3));
    }
    return lines.join(QLatin1Char('\n'));
}

}  // namespace

int robotFlashCommand(const QStringList& args) {
    const Arguments a(args, {"programmer", "port", "robot", "grid", "image"}, {"no-fuses"});
    if (!a.has("programmer") || !a.positional().isEmpty()) throw UsageError(kFlashUsage);
    const QString robotName = a.text("robot", QStringLiteral("prototype"));
    const RobotBoard* board = nullptr;
    for (const RobotBoard& b : kBoards)
        if (robotName == QLatin1String(b.name)) board = &b;
    if (!board)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "--robot %1: wants prototype or lab").arg(robotName));
    const QString grid = a.text("grid", QStringLiteral("5x5"));
    if (grid != QLatin1String("5x5") && grid != QLatin1String("10x10"))
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli",
                                        "--grid %1: images are built for 5x5 and 10x10; give another one with --image")
                .arg(grid));
    if (a.has("image") && a.has("grid"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--image and --grid: give one of them"));

    QString image;
    if (a.has("image")) {
        image = a.text("image");
        if (QFileInfo(image).isDir())
            throw RunFailure(
                QCoreApplication::translate("CrawlerLabCli", "--image %1: is a folder, not an image").arg(image));
        if (!QFileInfo(image).isFile())
            throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "--image %1: no such file").arg(image));
        image = QFileInfo(image).absoluteFilePath();
    } else {
        const QString name = QLatin1String(board->image) + (grid == QLatin1String("10x10") ? "-10x10" : "");
        image = findImage(name);
        if (image.isEmpty())
            throw RunFailure(QCoreApplication::translate(
                                 "CrawlerLabCli",
                                 "no firmware image %1.hex is installed beside %2 (the package installs it into "
                                 "/usr/lib/crawlerlab/firmware); give one with --image")
                                 .arg(name, QCoreApplication::applicationDirPath()));
    }
    checkImageFits(image, *board);
    const QString avrdude = QStandardPaths::findExecutable(QStringLiteral("avrdude"));
    if (avrdude.isEmpty())
        throw RunFailure(QCoreApplication::translate(
            "CrawlerLabCli", "avrdude is not installed: it writes the image (apt-get install avrdude)"));

    // avrdude reads the -U file name up to the first colon: a name with one is given relative to its folder.
    QStringList command = {QStringLiteral("-c"), a.text("programmer"), QStringLiteral("-p"),
                           QLatin1String(board->part)};
    if (a.has("port")) command << QStringLiteral("-P") << a.text("port");
    if (!a.has("no-fuses"))
        for (const QString& fuse : QString::fromLatin1(board->fuses).split(QLatin1Char(' ')))
            command << QStringLiteral("-U") << fuse;
    const QFileInfo file(image);
    // What the messages echo: the command with the image's full path, as a user would type it anywhere.
    const QString echoed =
        (command + QStringList{QStringLiteral("-U"), QStringLiteral("flash:w:%1:i").arg(image)}).join(QLatin1Char(' '));
    command << QStringLiteral("-U") << QStringLiteral("flash:w:%1:i").arg(file.fileName());

    QProcess process;
    process.setWorkingDirectory(file.absolutePath());
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(avrdude, command);
    if (!process.waitForStarted())
        throw RunFailure(
            QCoreApplication::translate("CrawlerLabCli", "cannot start %1: %2").arg(avrdude, process.errorString()));
    QByteArray output;
    QElapsedTimer clock;
    clock.start();
    qint64 lastOutput = 0, lastProgress = 0;
    // A port given as a path (a serial adapter, a pseudo-terminal) that vanishes (unplugged) stops avrdude at once.
    const QString port = a.text("port");
    const bool portIsPath = a.has("port") && QFileInfo::exists(port);
    while (!process.waitForFinished(250)) {
        const QByteArray part = process.readAll();
        if (!part.isEmpty()) {
            output += part;
            if (saysMoreThanNoAnswer(part)) lastOutput = clock.elapsed();
        }
        QString stop;
        if (portIsPath && !QFileInfo::exists(port))
            stop = QCoreApplication::translate("CrawlerLabCli",
                                               "the port %1 is gone (unplugged?) while avrdude was writing: avrdude "
                                               "is stopped; the chip may hold part of the image, flash it again")
                       .arg(port);
        else if (clock.elapsed() - lastOutput > kSilenceMs)
            stop = QCoreApplication::translate("CrawlerLabCli",
                                               "avrdude has said nothing for %1 s (the programmer does not answer): "
                                               "it is stopped")
                       .arg(kSilenceMs / 1000);
        else if (clock.elapsed() > kLimitMs)
            stop = QCoreApplication::translate("CrawlerLabCli", "avrdude did not finish within %1 minutes")
                       .arg(kLimitMs / 60000);
        if (!stop.isEmpty()) {
            process.kill();
            process.waitForFinished();
            // What avrdude said so far, each complaint once (it repeats "not responding" with every attempt).
            QStringList said = avrdudeError(QString::fromLocal8Bit(output)).split(QLatin1Char('\n'));
            said.removeDuplicates();
            said.removeAll(QString());
            throw RunFailure(stop + QStringLiteral(" (avrdude %1)").arg(echoed) +
                             (said.isEmpty() ? QString() : QStringLiteral(":\n") + said.join(QLatin1Char('\n'))));
        }
        if (clock.elapsed() - lastProgress >= kProgressEveryMs) {
            lastProgress = clock.elapsed();
            err(QCoreApplication::translate("CrawlerLabCli", "crawlerlab-cli robot flash: avrdude at work, %1 s\n")
                    .arg(lastProgress / 1000));
        }
    }
    output += process.readAll();
    const QString said = QString::fromLocal8Bit(output);
    if (process.exitStatus() != QProcess::NormalExit)  // Qt then holds the signal's number as the exit code
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "avrdude %1 was killed by signal %2 (%3):\n%4")
                             .arg(echoed)
                             .arg(process.exitCode())
                             .arg(QString::fromLocal8Bit(strsignal(process.exitCode())))
                             .arg(avrdudeError(said)));
    if (process.exitCode() != 0)
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "avrdude %1 failed (exit code %2):\n%3")
                             .arg(echoed)
                             .arg(process.exitCode())
                             .arg(avrdudeError(said)));
    out(QCoreApplication::translate("CrawlerLabCli", "flashed %1 into the %2 robot's %3 (avrdude %4)\n")
            .arg(QDir::toNativeSeparators(image), QLatin1String(board->name), QLatin1String(board->part), echoed));
    return 0;
}

}  // namespace crawlerlab::cli
