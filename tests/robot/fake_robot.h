// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A robot that answers from a function, behind a pseudo-terminal: for answers the firmware never gives (an unknown
// robot kind, a lab robot without its servo capability, a malformed frame), which crawlerlab-cli robot must
// still report clearly.
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <QString>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

#include "core/protocol/wire.h"
#include "tests/firmware/firmware_test_support.h"

namespace crawlerlab::testing {

class FakeRobot {
public:
    /** `answer` turns each command into the bytes sent back (empty: silence). */
    using Answer = std::function<std::vector<uint8_t>(const firmware_test::proto::Message&)>;

    explicit FakeRobot(Answer answer) : answer_(std::move(answer)) {
        char name[128] = {};
        if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0) return;
        termios raw;
        tcgetattr(slave_, &raw);
        cfmakeraw(&raw);
        tcsetattr(slave_, TCSANOW, &raw);
        // slave_ stays open: the CLI opens the terminal by name, and between its runs the master reads no hang-up.
        port = QString::fromLocal8Bit(name);
        thread_ = std::thread([this] { serve(); });
    }
    ~FakeRobot() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        if (master_ >= 0) close(master_);
        if (slave_ >= 0) close(slave_);
    }
    FakeRobot(const FakeRobot&) = delete;
    FakeRobot& operator=(const FakeRobot&) = delete;

    QString port;  ///< empty if no pseudo-terminal could be made

    /** The Hello the lab firmware sends, with `kind` and `capabilities` instead of its own. */
    static std::vector<uint8_t> hello(uint8_t seq, uint8_t kind, uint16_t capabilities) {
        firmware_test::proto::HelloInfo h{1, 0, 3, 1, 5, 5, capabilities, 128, 1, 1, 1, kind};
        return firmware_test::encode(firmware_test::proto::makeHelloReply(seq, h));
    }

    /**
     * `frame` (a whole wire frame) with payload byte `at` set to `value` and its CRC made right again: a frame
     * that passes every check of the wire and fails only its message's layout.
     */
    static std::vector<uint8_t> withPayloadByte(const std::vector<uint8_t>& frame, size_t at, uint8_t value) {
        namespace proto = firmware_test::proto;
        uint8_t body[proto::kMaxBodySize];
        size_t n = 0;
        if (proto::cobsDecode(frame.data() + 1, frame.size() - 2, body, sizeof body, n) != proto::Status::Ok) return {};
        body[3 + at] = value;  // after the header: type, sequence number, flags
        const uint16_t crc = proto::crc16(body, n - 2);
        body[n - 2] = static_cast<uint8_t>(crc & 0xFF);
        body[n - 1] = static_cast<uint8_t>(crc >> 8);
        std::vector<uint8_t> out(proto::kMaxWireSize);
        size_t written = 0;
        proto::cobsEncode(body, n, out.data() + 1, out.size() - 2, written);
        out[0] = 0;
        out[written + 1] = 0;
        out.resize(written + 2);
        return out;
    }

private:
    void serve() {
        firmware_test::ReplyDecoder decoder;  // decodes commands as well as answers
        while (!stop_) {
            pollfd p{master_, POLLIN, 0};
            if (poll(&p, 1, 20) <= 0 || !(p.revents & POLLIN)) continue;
            uint8_t buffer[256];
            const ssize_t n = read(master_, buffer, sizeof buffer);
            if (n <= 0) continue;
            for (const firmware_test::Reply& r : decoder.push(std::vector<uint8_t>(buffer, buffer + n))) {
                const std::vector<uint8_t> out = answer_(r.message);
                if (!out.empty() && write(master_, out.data(), out.size()) < 0) return;
            }
        }
    }

    Answer answer_;
    int master_ = -1, slave_ = -1;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace crawlerlab::testing
