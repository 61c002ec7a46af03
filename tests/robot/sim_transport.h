// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A RobotTransport without a serial port: it runs the virtual crawler in the
// calling thread on its simulated clock, so timeouts, retries and figures do
// not depend on how loaded the machine is.
#include <vector>

#include "firmware/sim/virtual_crawler.h"
#include "robotlink/robot_link.h"

namespace crawlerlab::robot::testing {

class SimTransport : public RobotTransport {
public:
    explicit SimTransport(firmware::VirtualCrawler& crawler) : crawler_(crawler) {}
    bool write(const uint8_t* data, size_t length) override {
        crawler_.send(data, length);
        return alive;
    }
    bool read(std::vector<uint8_t>& out, int timeoutMs) override {
        const double until = crawler_.seconds() + timeoutMs / 1000.0;
        while (alive && crawler_.seconds() < until) {
            if (!crawler_.run(0.001)) return false;
            const std::vector<uint8_t> bytes = crawler_.receive();
            if (!bytes.empty()) {
                out.insert(out.end(), bytes.begin(), bytes.end());
                return true;
            }
        }
        return alive;
    }
    double nowMs() const override { return crawler_.seconds() * 1000.0; }
    bool alive = true;

private:
    firmware::VirtualCrawler& crawler_;
};

}  // namespace crawlerlab::robot::testing
