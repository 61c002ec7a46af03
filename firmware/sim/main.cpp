// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// crawlerlab-vcrawler: the virtual crawler on a pseudo-terminal, so that
// CrawlerLab (or any serial program) connects to it exactly as to the robot. `--help` tells the options; the
// manual page is made from it.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include "firmware/sim/gait_watch.h"
#include "firmware/sim/lab_servo_bus.h"
#include "firmware/sim/pty_bridge.h"
#include "firmware/sim/simavr_log.h"
#include "firmware/sim/stk500_programmer.h"
#include "firmware/sim/virtual_crawler.h"

using crawlerlab::firmware::GaitWatch;
using crawlerlab::firmware::openBridge;
using crawlerlab::firmware::ProgrammableChip;
using crawlerlab::firmware::Stk500Programmer;
using crawlerlab::firmware::VirtualCrawler;
using crawlerlab::firmware::VirtualCrawlerOptions;
using crawlerlab::firmware::VirtualRobot;

namespace {

volatile std::sig_atomic_t stopRequested = 0;
void onSignal(int) {
    stopRequested = 1;
}
// SIGUSR1 silences the radio's noise, SIGUSR2 brings it back: a soak reads the robot's true tables in between.
volatile std::sig_atomic_t noiseWanted = -1;  // -1: no change asked, 0: off, 1: on
void onNoiseSignal(int signal) {
    noiseWanted = signal == SIGUSR2 ? 1 : 0;
}

const char* const kUsage =
    "usage: crawlerlab-vcrawler [--robot prototype|lab] [--elf FILE] [--pty PATH] [--invert] [--autostart]\n"
    "       [--reset-learning] [--speed realtime|max|FACTOR] [--drop P] [--corrupt P] [--seed N]\n"
    "       [--seconds N] [--grid RxC] [--payload KG] [--surface carpet|table|snow] [--slip S]\n"
    "       [--algorithm value-iteration|qlearning] [--exploration counter|epsilon-greedy]\n"
    "       [--programmer-pty PATH [--blank] [--worn-flash]] [--report]\n";

const char* const kHelp =
    "The Crawler robot's firmware running in a simulated ATmega32 or ATmega644P (simavr), with the kinematic\n"
    "crawler as its body, behind a pseudo-terminal that crawlerlab-cli robot, the workbench or any serial program\n"
    "opens like the robot's radio link.\n"
    "\n"
    "Options:\n"
    "  --robot R         prototype (default: the ATmega32 with two PWM servos) or lab (the ATmega644P with\n"
    "                    AX-12 servos on a bus)\n"
    "  --elf FILE        the firmware image to run (default: the robot's installed image for the grid, else\n"
    "                    the build's; images are built for 5x5 and 10x10)\n"
    "  --pty PATH        a symlink at PATH to the pseudo-terminal (default: only printed on stderr)\n"
    "  --invert          the servos turn the other way round\n"
    "  --autostart       the robot starts learning at power-on\n"
    "  --reset-learning  the robot forgets what its EEPROM holds\n"
    "  --speed S         realtime (default), max, or a factor of real time greater than 0\n"
    "  --drop P          probability in [0, 1] that the radio loses a byte, each direction\n"
    "  --corrupt P       probability in [0, 1] that a byte arrives with bits flipped\n"
    "  --seed N          the seed of the radio's and the wheel's noise and of the robot's exploration\n"
    "                    (decimal, 0 to 4294967295, default 1)\n"
    "  --seconds N       stop after N simulated seconds, N > 0 (default: run until SIGINT or SIGTERM)\n"
    "  --grid RxC        the firmware's grid, 2x2 to 10x10 (default 5x5)\n"
    "  --payload KG      the lab robot's load in kg, 0 to 20 (--robot lab only)\n"
    "  --surface S       the ground: carpet (default), table or snow\n"
    "  --slip S          the standard deviation of the prototype's wheel slip, 0 to 1\n"
    "  --algorithm A     value-iteration (the robot's default) or qlearning, set at power-up\n"
    "  --exploration E   counter (the robot's default where it has it) or epsilon-greedy, set at power-up\n"
    "  --programmer-pty PATH\n"
    "                    an STK500v1 in-system programmer on the robot's MCU, at a second pseudo-terminal\n"
    "                    with a symlink at PATH, for avrdude -c arduino (crawlerlab-cli robot flash): the MCU\n"
    "                    stops while it is programmed and runs the new flash when the programmer lets go\n"
    "  --blank           the MCU's memories are erased, as a new chip's: nothing runs until it is flashed\n"
    "  --worn-flash      the MCU's flash has a worn cell (byte 0 reads 0x00), so that a verify fails\n"
    "  --report          print the simulated time, the encoder, the sweeps' timing and the time to the gait\n"
    "                    at the end\n"
    "  --help            print this help and exit\n"
    "  --version         print the version and exit\n"
    "\n"
    "Signals:\n"
    "  SIGINT, SIGTERM   stop\n"
    "  SIGUSR1           the radio's noise (--drop, --corrupt) off: a clean line, e.g. for a soak to read the\n"
    "                    robot's true tables through\n"
    "  SIGUSR2           the noise on again\n"
    "\n"
    "Exit status:\n"
    "  0                 stopped (SIGINT, SIGTERM or --seconds)\n"
    "  1                 the firmware stopped or crashed (without --programmer-pty), a terminal or the\n"
    "                    firmware could not be opened, or the --report could not be written\n"
    "  2                 a bad command line\n";

// --help and --version: what did not reach standard output (a full disk) is a failure, as for crawlerlab-cli.
int printed() {
    if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return 0;
    std::fprintf(stderr, "crawlerlab-vcrawler: cannot write standard output: %s\n", std::strerror(errno));
    return 1;
}

int usage(const std::string& message) {
    std::fprintf(stderr, "crawlerlab-vcrawler: %s\n%s", message.c_str(), kUsage);
    return 2;
}

/**
 * `text` as a decimal number in [low, high], the whole of it; false for anything else (empty, spaces around it,
 * hex, trailing text, NaN): strtod alone would take " 1" or 0x10, which the help does not promise.
 */
bool parseNumber(const char* text, double low, double high, double& value) {
    if (*text == '\0' || std::strspn(text, "0123456789.eE+-") != std::strlen(text)) return false;
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !(parsed >= low && parsed <= high)) return false;
    value = parsed;
    return true;
}

/**
 * The firmware image `name` the robot runs by default: the installed one beside the program (bin/ ->
 * CRAWLERLAB_BINDIR_TO_FIRMWAREDIR), so that a package or an install needs no --elf; else `built`, the one of the
 * build this program comes from.
 */
std::string defaultFirmware(const std::string& name, const char* built) {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
        self[n] = '\0';
        std::string dir(self);
        dir.erase(dir.find_last_of('/'));
        const std::string installed = dir + "/" CRAWLERLAB_BINDIR_TO_FIRMWAREDIR "/" + name + ".elf";
        char resolved[4096];
        if (access(installed.c_str(), R_OK) == 0 && realpath(installed.c_str(), resolved)) return resolved;
    }
    return built;
}

/** Writes `bytes` to the terminal `fd`; what does not fit (nobody reads and its buffer is full) is lost. */
void writeAll(int fd, const std::vector<uint8_t>& bytes) {
    for (size_t done = 0; done < bytes.size();) {
        const ssize_t w = write(fd, bytes.data() + done, bytes.size() - done);
        if (w <= 0) break;
        done += static_cast<size_t>(w);
    }
}

/** The gait lines of --report (docs/hardware.md, "The virtual crawler"). */
void printGait(const GaitWatch& gait, const VirtualCrawlerOptions& options) {
    const auto& best = gait.best();
    std::printf("gait: surface %s, gamma %.4f, best cycle %d moves, %.3f counts per move\n",
                crawlerlab::core::surfaceName(options.surface), gait.gamma() / 32768.0, best.length,
                best.averageReward);
    const auto& c = gait.cycle();
    if (gait.nearStep() >= 0)
        std::printf("gait: the greedy cycle pays >= 90 %% of the best from step %lld (%.2f s) to the end\n",
                    static_cast<long long>(gait.nearStep()), gait.nearSeconds());
    else
        std::printf("gait: the greedy cycle pays < 90 %% of the best at the end\n");
    if (gait.reachedStep() >= 0)
        std::printf("gait: the greedy cycle is the best from step %lld (%.2f s) to the end (step %u)\n",
                    static_cast<long long>(gait.reachedStep()), gait.reachedSeconds(), gait.steps());
    else
        std::printf("gait: the greedy cycle is not the best at the end (step %u): %s, %.3f counts per move\n",
                    gait.steps(), c.found ? (std::to_string(c.length) + " moves").c_str() : "no cycle",
                    c.found ? c.averageReward : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
    crawlerlab::firmware::sendSimavrMessagesToStderr();
    VirtualCrawlerOptions options;
    std::string link, programmerLink;
    bool blank = false, worn = false;
    double speed = 1;  // 0 = as fast as possible
    double seconds = 0;
    bool report = false, payloadGiven = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            // One synopsis line, as manual pages have it (help2man makes this program's page from --help); every
            // option is in the list below, and a usage error prints the long synopsis.
            std::printf("Usage: crawlerlab-vcrawler [OPTION]...\n\n%s", kHelp);
            return printed();
        }
        if (arg == "--version") {
            std::printf("crawlerlab-vcrawler " CRAWLERLAB_VERSION "\n");
            return printed();
        }
        if (arg == "--invert")
            options.invert = true;
        else if (arg == "--autostart")
            options.autostart = true;
        else if (arg == "--reset-learning")
            options.resetLearning = true;
        else if (arg == "--report")
            report = true;
        else if (arg == "--blank")
            blank = true;
        else if (arg == "--worn-flash")
            worn = true;
        else if (arg.rfind("--", 0) != 0 || i + 1 >= argc)
            return usage("unknown or incomplete argument " + arg);
        else {
            const char* v = argv[++i];
            double number = 0;
            const std::string bad = arg + " " + v + ": ";
            // An empty file, link or name is a quoting slip ("$UNSET"), never "the default".
            if (*v == '\0') return usage(arg + ": the value is empty");
            if (arg == "--elf")
                options.elf = v;
            else if (arg == "--robot") {
                if (std::strcmp(v, "lab") == 0)
                    options.robot = VirtualRobot::Lab;
                else if (std::strcmp(v, "prototype") == 0)
                    options.robot = VirtualRobot::Prototype;
                else
                    return usage(bad + "wants prototype or lab");
            } else if (arg == "--payload") {
                payloadGiven = true;
                if (!parseNumber(v, 0, 20, options.masses.payloadKg))
                    return usage(bad + "wants a mass in kg from 0 to 20");
            } else if (arg == "--pty")
                link = v;
            else if (arg == "--programmer-pty")
                programmerLink = v;
            else if (arg == "--drop" || arg == "--corrupt") {
                if (!parseNumber(v, 0, 1, number)) return usage(bad + "wants a probability from 0 to 1");
                (arg == "--drop" ? options.dropRate : options.corruptRate) = number;
            } else if (arg == "--seed") {
                // Decimal digits only: strtod would also take 0x10 or 1e3, which the help does not promise.
                if (std::strspn(v, "0123456789") != std::strlen(v) || !parseNumber(v, 0, 4294967295.0, number))
                    return usage(bad + "wants a whole number from 0 to 4294967295");
                // The radio's and the wheel's noise, and the robot's exploration (SetSeed at power-up): runs differ.
                options.noiseSeed = static_cast<uint32_t>(number);
                options.robotSeed = static_cast<int64_t>(number);
            } else if (arg == "--seconds") {
                // 0 would be "forever", which leaving the option out already says.
                if (!parseNumber(v, 0, 1e9, number) || number <= 0)
                    return usage(bad + "wants seconds greater than 0, up to 1e9");
                seconds = number;
            } else if (arg == "--grid") {
                char tail = 0;
                // sscanf's %d would skip spaces: the grid is digits, 'x' and digits only.
                if (std::strspn(v, "0123456789x") != std::strlen(v) ||
                    std::sscanf(v, "%dx%d%c", &options.rows, &options.cols, &tail) != 2 || options.rows < 2 ||
                    options.rows > 10 || options.cols < 2 || options.cols > 10)
                    return usage(bad + "wants RxC, each from 2 to 10");
            } else if (arg == "--speed") {
                if (std::strcmp(v, "max") == 0)
                    speed = 0;
                else if (std::strcmp(v, "realtime") == 0)
                    speed = 1;
                else if (!parseNumber(v, 1e-6, 1e6, speed))
                    return usage(bad + "wants realtime, max or a factor from 1e-6 to 1e6");
            } else if (arg == "--slip") {
                if (!parseNumber(v, 0, 1, options.slip))
                    return usage(bad + "wants a number from 0 to 1 (the standard deviation of the wheel's slip)");
            } else if (arg == "--surface") {
                if (!crawlerlab::core::surfaceFromName(v, &options.surface))
                    return usage(bad + "wants carpet, table or snow");
            } else if (arg == "--exploration") {
                // SetExploration at power-up: the robot's default is the counter rule where it has it.
                if (std::strcmp(v, "counter") == 0)
                    options.robotExploration = 1;
                else if (std::strcmp(v, "epsilon-greedy") == 0)
                    options.robotExploration = 0;
                else
                    return usage(bad + "wants counter or epsilon-greedy");
            } else if (arg == "--algorithm") {
                // SetAlgorithm at power-up, before the exploration: the robot's default is value iteration.
                if (std::strcmp(v, "value-iteration") == 0)
                    options.robotAlgorithm = 0;
                else if (std::strcmp(v, "qlearning") == 0)
                    options.robotAlgorithm = 1;
                else
                    return usage(bad + "wants value-iteration or qlearning");
            } else {
                return usage("unknown argument " + arg);
            }
        }
    }
    if ((blank || worn) && programmerLink.empty()) return usage("--blank and --worn-flash want --programmer-pty");
    if (!link.empty() && link == programmerLink)
        return usage("--pty and --programmer-pty " + link + ": the two terminals want two paths");
    if (payloadGiven && options.robot != VirtualRobot::Lab)
        return usage("--payload: only the lab robot (--robot lab) carries a load");
    if (blank && !options.elf.empty()) return usage("--blank and --elf: a blank chip runs no image");
    if (options.elf.empty() && !blank) {
        // The built images are 5x5 and 10x10; another grid needs its own build (firmware/README.md).
        const bool lab = options.robot == VirtualRobot::Lab;
        if (options.rows == 5 && options.cols == 5)
            options.elf = lab ? defaultFirmware("crawlerlab-firmware-lab", CRAWLERLAB_LAB_FIRMWARE)
                              : defaultFirmware("crawlerlab-firmware", CRAWLERLAB_DEFAULT_FIRMWARE);
        else if (options.rows == 10 && options.cols == 10)
            options.elf = lab ? defaultFirmware("crawlerlab-firmware-lab-10x10", CRAWLERLAB_LAB_10X10_FIRMWARE)
                              : defaultFirmware("crawlerlab-firmware-10x10", CRAWLERLAB_10X10_FIRMWARE);
        else
            return usage("no image is built for that grid: build one (firmware/README.md) and give it with --elf");
    }
    std::string error;
    // The programmer's chip is the robot's MCU: erased for --blank, else holding the image it runs.
    ProgrammableChip chip;
    std::unique_ptr<Stk500Programmer> programmer;
    if (!programmerLink.empty()) {
        if (!VirtualCrawler::blankChip(options.robot, chip, error)) {
            std::fprintf(stderr, "crawlerlab-vcrawler: %s\n", error.c_str());
            return 1;
        }
        if (worn) chip.wornFlashByte = 0;
        programmer.reset(new Stk500Programmer(chip));
    }
    std::unique_ptr<VirtualCrawler> crawler;
    std::unique_ptr<GaitWatch> gait;  // watches the crawler it was made with: made again with a flashed one
    if (!blank) {
        crawler.reset(new VirtualCrawler);
        if (!crawler->start(options, error)) {
            std::fprintf(stderr, "crawlerlab-vcrawler: %s\n", error.c_str());
            return 1;
        }
        std::fprintf(stderr, "crawlerlab-vcrawler: firmware %s\n", options.elf.c_str());
        if (programmer) crawler->copyMemories(chip);
        gait.reset(new GaitWatch(*crawler, options));
        if (report && !gait->ok())
            std::fprintf(stderr,
                         "crawlerlab-vcrawler: no gait report: the firmware has no crawler_probe, or --grid is not "
                         "2x2 to 10x10\n");
    } else {
        std::fprintf(stderr, "crawlerlab-vcrawler: a blank MCU: nothing runs until it is flashed\n");
    }
    int slave = -1, programmerSlave = -1, programmerMaster = -1;
    const int master = openBridge(link, "serial port", slave);
    if (programmer) programmerMaster = openBridge(programmerLink, "programmer", programmerSlave);
    if (master < 0 || (programmer && programmerMaster < 0)) {
        std::fprintf(stderr, "crawlerlab-vcrawler: cannot open a pseudo-terminal\n");
        return 1;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGUSR1, onNoiseSignal);
    std::signal(SIGUSR2, onNoiseSignal);

    // Slices of 1 ms of simulated time: answer the programmer, read what the host wrote, run, write what the
    // robot sent, and at a finite speed sleep until the wall clock has caught up with simulated time / speed.
    // While the MCU is held in reset (or blank) the time passes without it: the radio's bytes go nowhere.
    const auto wallStart = std::chrono::steady_clock::now();
    const double slice = 0.001;
    double clock = 0;
    int status = 0;
    while (!stopRequested && (seconds <= 0 || clock < seconds)) {
        uint8_t in[512];
        if (programmer) {
            const ssize_t p = read(programmerMaster, in, sizeof in);
            if (p > 0) writeAll(programmerMaster, programmer->receive(in, static_cast<size_t>(p)));
            if (programmer->programming() && crawler) {
                std::fprintf(stderr, "crawlerlab-vcrawler: programming: the MCU is held in reset\n");
                gait.reset();
                crawler.reset();
            }
            // Out of reset, the MCU runs what its flash holds; an erased one stays silent.
            if (programmer->takeRelease()) {
                const bool erased =
                    std::all_of(chip.flash.begin(), chip.flash.end(), [](uint8_t b) { return b == 0xFF; });
                std::fprintf(stderr, "crawlerlab-vcrawler: the programmer let go: %s; %s\n",
                             programmer->sessionSummary().c_str(),
                             erased ? "the flash is erased, nothing runs" : "the MCU runs its flash");
                options.flash = chip.flash;
                options.eeprom = chip.eeprom;
                if (!erased) {
                    crawler.reset(new VirtualCrawler);
                    if (!crawler->start(options, error)) {
                        std::fprintf(stderr, "crawlerlab-vcrawler: %s\n", error.c_str());
                        crawler.reset();
                    } else {
                        gait.reset(new GaitWatch(*crawler, options));
                    }
                }
            }
        }
        if (noiseWanted >= 0 && crawler) {
            const bool on = noiseWanted == 1;
            crawler->setNoise(on ? options.dropRate : 0, on ? options.corruptRate : 0);
            noiseWanted = -1;
        }
        const ssize_t n = read(master, in, sizeof in);
        if (crawler) {
            if (n > 0) crawler->send(in, static_cast<size_t>(n));
            if (!crawler->run(slice)) {
                std::fprintf(stderr, "crawlerlab-vcrawler: the firmware stopped or crashed at %.3f s%s\n",
                             crawler->seconds(), programmer ? "; the programmer can flash another" : "");
                // With a programmer on it the MCU stays there to be flashed again, as a real robot's does; its
                // line must not vanish under avrdude, which may still be reading the last answer.
                if (programmer) {
                    gait.reset();
                    crawler.reset();
                    continue;
                }
                status = 1;
                break;
            }
            writeAll(master, crawler->receive());
        }
        clock += slice;
        // Real time, or a pause of a millisecond now and then at full speed while nothing runs.
        if (speed > 0 || !crawler) {
            const auto due = wallStart + std::chrono::duration<double>(clock / (speed > 0 ? speed : 1));
            std::this_thread::sleep_until(speed > 0 ? due
                                                    : std::chrono::steady_clock::now() + std::chrono::milliseconds(1));
        }
    }
    if (report && crawler) {
        const auto& m = crawler->marks();
        std::printf(
            "simulated %.3f s; encoder %lld ticks; body x %.1f; sweeps %llu, cycles min %llu mean %.0f max %llu\n",
            crawler->seconds(), static_cast<long long>(crawler->encoderTicks()), crawler->bodyX(),
            static_cast<unsigned long long>(m.count), static_cast<unsigned long long>(m.min),
            m.count ? static_cast<double>(m.total) / m.count : 0.0, static_cast<unsigned long long>(m.max));
        if (crawlerlab::firmware::LabServoBus* bus = crawler->servoBus()) {
            const auto& b = bus->stats();
            std::printf("servo bus: %llu bytes to the servos, %llu back in %llu answers, %.0f us of line time\n",
                        static_cast<unsigned long long>(b.bytesToServos),
                        static_cast<unsigned long long>(b.bytesFromServos), static_cast<unsigned long long>(b.answers),
                        b.busyMicroseconds);
        }
        std::printf("stack: %d of %d bytes between .bss and the top of RAM never used\n", crawler->stackHeadroom(),
                    crawler->stackSpace());
        if (gait && gait->ok()) printGait(*gait, options);
        // A report that did not reach standard output (a full disk) is lost: a failure, as for --help.
        if (printed() != 0) status = 1;
    }
    if (!link.empty()) unlink(link.c_str());
    if (!programmerLink.empty()) unlink(programmerLink.c_str());
    close(master);
    close(slave);
    if (programmer) {
        close(programmerMaster);
        close(programmerSlave);
    }
    return status;
}
