// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// crawlerlab-vcrawler: the virtual crawler on a pseudo-terminal, so that
// CrawlerLab (or any serial program) connects to it exactly as to the robot.
//   crawlerlab-vcrawler [--robot prototype|lab] [--elf FILE] [--pty PATH] [--invert] [--autostart]
//                       [--speed realtime|max|FACTOR] [--surface carpet|table|snow]
//                       [--drop P] [--corrupt P] [--seed N] [--seconds N] [--grid RxC]
//                       [--payload KG] [--report]
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "firmware/sim/lab_servo_bus.h"
#include "firmware/sim/virtual_crawler.h"

using crawlerlab::firmware::VirtualCrawler;
using crawlerlab::firmware::VirtualCrawlerOptions;
using crawlerlab::firmware::VirtualRobot;

namespace {

volatile std::sig_atomic_t stopRequested = 0;
void onSignal(int) {
    stopRequested = 1;
}

int usage(const char* message) {
    std::fprintf(stderr,
                 "crawlerlab-vcrawler: %s\n"
                 "usage: crawlerlab-vcrawler [--robot prototype|lab] [--elf FILE] [--pty PATH] [--invert] [--autostart]\n"
                 "       [--reset-learning] [--speed realtime|max|FACTOR] [--surface carpet|table|snow]\n"
                 "       [--drop P] [--corrupt P] [--seed N] [--seconds N] [--grid RxC] [--payload KG] [--report]\n",
                 message);
    return 2;
}

/**
 * Removes `link` when this process ends, however it ends: a child waits on a pipe whose only writer is this
 * process, so the pipe's end of file comes with our exit, even a SIGKILL. A killed robot's port must vanish,
 * as an unplugged robot's /dev/ttyUSB0 does: Linux hands the freed pseudo-terminal's number to the next program
 * that asks, and a host reconnecting through a stale link would talk to that program's robot instead.
 */
bool removeLinkAtExit(const std::string& link, const char* target) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    const pid_t child = fork();
    if (child < 0) return false;
    if (child == 0) {
        // Only the pipe's reading end stays open here: the pseudo-terminal must close when the parent dies, and
        // whoever reads the parent's output sees its end when the parent ends.
        for (int fd = 0; fd < 1024; ++fd)
            if (fd != fds[0]) close(fd);
        char byte;
        ssize_t n;
        do n = read(fds[0], &byte, 1);
        while (n > 0 || (n < 0 && errno == EINTR));
        // A crawler started again on the same path has made its own link: leave that one.
        char now[128] = {};
        if (readlink(link.c_str(), now, sizeof now - 1) > 0 && std::strcmp(now, target) == 0) unlink(link.c_str());
        _exit(0);  // no atexit handlers (the sanitizers' leak check belongs to the parent)
    }
    close(fds[0]);  // the writing end stays open, unused, until this process ends
    return true;
}

/** A raw pseudo-terminal pair; the slave's name gets a symlink at `link`. -1 on failure. */
int openBridge(const std::string& link, int& slave) {
    int master = -1;
    char name[128];
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0) return -1;
    termios t;
    tcgetattr(slave, &t);
    cfmakeraw(&t);  // binary frames: no echo, no line editing, no CR/LF mapping
    tcsetattr(slave, TCSANOW, &t);
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    if (!link.empty()) {
        unlink(link.c_str());
        if (symlink(name, link.c_str()) != 0) {
            std::perror("symlink");
            return -1;
        }
    }
    if (!link.empty() && !removeLinkAtExit(link, name)) {
        std::perror("fork");
        return -1;
    }
    std::fprintf(stderr, "crawlerlab-vcrawler: serial port %s%s%s\n", name, link.empty() ? "" : " -> ",
                 link.c_str());
    return master;
}

}  // namespace

int main(int argc, char** argv) {
    VirtualCrawlerOptions options;
    std::string link;
    double speed = 1;  // 0 = as fast as possible
    double seconds = 0;
    bool report = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        const char* v = nullptr;
        if (arg == "--robot" && (v = value())) {
            if (std::strcmp(v, "lab") == 0) options.robot = VirtualRobot::Lab;
            else if (std::strcmp(v, "prototype") != 0) return usage("--robot wants prototype or lab");
        } else if (arg == "--payload" && (v = value())) {
            char* end = nullptr;
            options.masses.payloadKg = std::strtod(v, &end);
            if (end == v || *end != 0 || !(options.masses.payloadKg >= 0 && options.masses.payloadKg <= 20))
                return usage("--payload wants a mass in kg from 0 to 20");
        } else if (arg == "--invert") options.invert = true;
        else if (arg == "--autostart") options.autostart = true;
        else if (arg == "--reset-learning") options.resetLearning = true;
        else if (arg == "--report") report = true;
        else if (arg == "--elf" && (v = value())) options.elf = v;
        else if (arg == "--pty" && (v = value())) link = v;
        else if (arg == "--drop" && (v = value())) options.dropRate = std::atof(v);
        else if (arg == "--corrupt" && (v = value())) options.corruptRate = std::atof(v);
        else if (arg == "--seed" && (v = value())) options.noiseSeed = static_cast<uint32_t>(std::atol(v));
        else if (arg == "--seconds" && (v = value())) seconds = std::atof(v);
        else if (arg == "--grid" && (v = value())) {
            if (std::sscanf(v, "%dx%d", &options.rows, &options.cols) != 2) return usage("--grid wants RxC");
        } else if (arg == "--surface" && (v = value())) {
            // The kinematic crawler's surfaces with its defaults (docs/crawler.md).
            if (std::strcmp(v, "carpet") == 0)
                options.surface = crawlerlab::core::carpetSurface();
            else if (std::strcmp(v, "table") == 0)
                options.surface = crawlerlab::core::tableSurface(0.75f, 0.35f);
            else if (std::strcmp(v, "snow") == 0)
                options.surface = crawlerlab::core::snowSurface(12, 0.5f);
            else
                return usage("--surface wants carpet, table or snow");
        } else if (arg == "--speed" && (v = value())) {
            speed = std::strcmp(v, "max") == 0 ? 0 : std::strcmp(v, "realtime") == 0 ? 1 : std::atof(v);
            if (speed < 0) return usage("--speed wants realtime, max or a positive factor");
        } else {
            return usage(("unknown or incomplete argument " + arg).c_str());
        }
    }
    if (options.elf.empty()) {
        // The built images are 5x5 and 10x10; another grid needs its own build (firmware/README.md).
        const bool lab = options.robot == VirtualRobot::Lab;
        if (options.rows == 5 && options.cols == 5)
            options.elf = lab ? CRAWLERLAB_LAB_FIRMWARE : CRAWLERLAB_DEFAULT_FIRMWARE;
        else if (options.rows == 10 && options.cols == 10)
            options.elf = lab ? CRAWLERLAB_LAB_10X10_FIRMWARE : CRAWLERLAB_10X10_FIRMWARE;
        else
            return usage("no image is built for that grid: build one (firmware/README.md) and give it with --elf");
    }
    VirtualCrawler crawler;
    std::string error;
    if (!crawler.start(options, error)) return usage(error.c_str());
    int slave = -1;
    const int master = openBridge(link, slave);
    if (master < 0) return usage("cannot open a pseudo-terminal");
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    // Slices of 1 ms of simulated time: read what the host wrote, run, write what the robot sent, and at a finite
    // speed sleep until the wall clock has caught up with simulated time / speed.
    const auto wallStart = std::chrono::steady_clock::now();
    const double slice = 0.001;
    int status = 0;
    while (!stopRequested && (seconds <= 0 || crawler.seconds() < seconds)) {
        uint8_t in[256];
        const ssize_t n = read(master, in, sizeof in);
        if (n > 0) crawler.send(in, static_cast<size_t>(n));
        if (!crawler.run(slice)) {
            std::fprintf(stderr, "crawlerlab-vcrawler: the firmware stopped or crashed at %.3f s\n", crawler.seconds());
            status = 1;
            break;
        }
        const std::vector<uint8_t> out = crawler.receive();
        for (size_t done = 0; done < out.size();) {
            const ssize_t w = write(master, out.data() + done, out.size() - done);
            if (w <= 0) break;  // nobody reads the terminal and its buffer is full: the radio loses the bytes
            done += static_cast<size_t>(w);
        }
        if (speed > 0) {
            const auto due = wallStart + std::chrono::duration<double>(crawler.seconds() / speed);
            std::this_thread::sleep_until(due);
        }
    }
    if (report) {
        const auto& m = crawler.marks();
        std::printf("simulated %.3f s; encoder %lld ticks; body x %.1f; sweeps %llu, cycles min %llu mean %.0f max %llu\n",
                    crawler.seconds(), static_cast<long long>(crawler.encoderTicks()), crawler.bodyX(),
                    static_cast<unsigned long long>(m.count), static_cast<unsigned long long>(m.min),
                    m.count ? static_cast<double>(m.total) / m.count : 0.0, static_cast<unsigned long long>(m.max));
        if (crawlerlab::firmware::LabServoBus* bus = crawler.servoBus()) {
            const auto& b = bus->stats();
            std::printf("servo bus: %llu bytes to the servos, %llu back in %llu answers, %.0f us of line time\n",
                        static_cast<unsigned long long>(b.bytesToServos),
                        static_cast<unsigned long long>(b.bytesFromServos), static_cast<unsigned long long>(b.answers),
                        b.busyMicroseconds);
        }
    }
    if (!link.empty()) unlink(link.c_str());
    close(master);
    close(slave);
    return status;
}
