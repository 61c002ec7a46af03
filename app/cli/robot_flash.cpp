// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// `crawlerlab-cli robot flash`: the robot's firmware image into its MCU through an in-system programmer, by
// Debian's avrdude, with the part and the fuses of that robot (docs/hardware.md says why those fuses).
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>

#include "arguments.h"
#include "commands.h"

namespace crawlerlab::cli {

namespace {

const char* const kFlashUsage =
    "robot flash --programmer ID [--port P] [--robot prototype|lab] [--grid 5x5|10x10] [--image FILE.hex]\n"
    "[--no-fuses], ID an avrdude programmer: usbasp, avrisp2, arduino, stk500v1, ... (avrdude -c ?)";

struct RobotBoard {
    const char* name;
    const char* part;   ///< avrdude's part id
    const char* image;  ///< the firmware image's base name, 5x5
    const char* fuses;  ///< avrdude -U operations for the fuses
};

// The prototype's ATmega32 and the lab board's ATmega644P, both on a 16 MHz crystal with JTAG off.
const RobotBoard kBoards[] = {
    {"prototype", "m32", "crawlerlab-firmware", "lfuse:w:0xff:m hfuse:w:0xc9:m"},
    {"lab", "m644p", "crawlerlab-firmware-lab", "lfuse:w:0xff:m hfuse:w:0xd1:m efuse:w:0xfd:m"},
};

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
            line.contains(QLatin1String("not found")) || line.contains(QLatin1String("Double check")))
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
        if (!QFileInfo(image).isFile())
            throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "--image %1: no such file").arg(image));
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
    command << QStringLiteral("-U") << QStringLiteral("flash:w:%1:i").arg(file.fileName());

    QProcess process;
    process.setWorkingDirectory(file.absolutePath());
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(avrdude, command);
    if (!process.waitForStarted())
        throw RunFailure(
            QCoreApplication::translate("CrawlerLabCli", "cannot start %1: %2").arg(avrdude, process.errorString()));
    // Writing and verifying 64 KiB over a slow ISP takes a minute at most; a programmer that hangs is not waited
    // for forever.
    if (!process.waitForFinished(5 * 60 * 1000)) {
        process.kill();
        process.waitForFinished();
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "avrdude did not finish within 5 minutes"));
    }
    const QString output = QString::fromLocal8Bit(process.readAll());
    if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0)
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "avrdude %1 failed (exit code %2):\n%3")
                             .arg(command.join(QLatin1Char(' ')))
                             .arg(process.exitCode())
                             .arg(avrdudeError(output)));
    out(QCoreApplication::translate("CrawlerLabCli", "flashed %1 into the %2 robot's %3 (avrdude %4)\n")
            .arg(QDir::toNativeSeparators(image), QLatin1String(board->name), QLatin1String(board->part),
                 command.join(QLatin1Char(' '))));
    return 0;
}

}  // namespace crawlerlab::cli
