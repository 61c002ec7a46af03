// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `robot`: the Crawler (or the virtual crawler) over its serial link, one command per run. Every run starts a
// session with Hello and ends with the link statistics on stderr, so a noisy radio shows in every output.
#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "arguments.h"
#include "commands.h"
#include "core/robot_gait.h"
#include "robotlink/robot_link.h"
#include "robotlink/serial_transport.h"
#include "sdk/atomic_save.h"

namespace crawlerlab::cli {

namespace {

namespace proto = core::protocol;
using robot::LinkError;
using robot::RobotLink;

const char* const kRobotUsage =
    "robot --port P [--baud B] [--retries N] [--timeout MS] [--json] COMMAND, COMMAND one of hello, status, start,\n"
    "stop, get [--out FILE], put FILE, set gamma|epsilon|alpha|algorithm|exploration|seed VALUE, counter,\n"
    "reset-counter, monitor [--seconds N]";

QJsonObject statsJson(const robot::LinkStats& s) {
    return {{"frames_good", double(s.framesGood)},
            {"frames_bad", double(s.framesBad)},
            {"frames_retried", double(s.framesRetried)},
            {"naks", double(s.naks)},
            {"telemetry", double(s.telemetry)},
            {"telemetry_lost", double(s.telemetryLost)},
            {"bytes_sent", double(s.bytesSent)},
            {"bytes_received", double(s.bytesReceived)},
            {"seconds", s.seconds},
            {"bytes_per_second", s.bytesPerSecond()}};
}

QJsonObject statusJson(const proto::StatusInfo& s) {
    return {{"walking", (s.mode & proto::ModeWalking) != 0},
            {"telemetry", (s.mode & proto::ModeTelemetry) != 0},
            {"algorithm", s.algorithm == 1 ? "qlearning" : "value-iteration"},
            {"exploration", s.mode & proto::ModeCounterExploration ? "counter" : "epsilon-greedy"},
            {"gamma", proto::fromQ15(s.gamma)},
            {"epsilon", proto::fromQ15(s.epsilon)},
            {"alpha", proto::fromQ15(s.alpha)},
            {"gamma_q15", s.gamma},
            {"epsilon_q15", s.epsilon},
            {"alpha_q15", s.alpha},
            {"counter", s.counter},
            {"steps", double(s.steps)},
            {"state", s.state}};
}

// Tables as JSON: rewards are integers (encoder counts), values doubles; Q16.16 fits a double exactly, so a table
// written by `get` goes back by `put` bit for bit (core's float conversion would round it).
QJsonObject tablesJson(const proto::HelloInfo& h, const std::vector<uint8_t>& r, const std::vector<uint8_t>& v) {
    QJsonArray rewards, values;
    for (size_t i = 0; i + 1 < r.size(); i += 2) rewards.append(proto::readI16(&r[i]));
    for (size_t i = 0; i + 3 < v.size(); i += 4) values.append(proto::readI32(&v[i]) / 65536.0);
    return {{"rows", h.rows},
            {"cols", h.cols},
            {"rewards", rewards},
            {"values", values},
            {"rewards_crc", proto::crc16(r.data(), r.size())},
            {"values_crc", proto::crc16(v.data(), v.size())}};
}

// The robot's greedy cycle from the start cell on its own R and V, computed as the GUI's robot panel and the
// virtual crawler's report compute it (core/robot_gait.h); its average is in the robot's own (learned) counts.
core::PolicyCycle greedyCycle(const proto::HelloInfo& h, const std::vector<uint8_t>& r, const std::vector<uint8_t>& v,
                              uint16_t gammaQ15) {
    const core::CompactGrid grid = {h.rows, h.cols};
    const int states = grid.states();
    std::vector<int16_t> rewards(states * 4);
    std::vector<core::Value> values(states), beliefRewards(states * 4);
    std::vector<core::StateId> next(states * 4);
    std::vector<core::ActionMask> policy(states);
    for (int i = 0; i < states * 4; ++i) {
        rewards[i] = proto::readI16(&r[i * 2]);
        beliefRewards[i] = rewards[i];
        next[i] = core::compactNext(grid, static_cast<uint16_t>(i / 4), i % 4);
    }
    for (int s = 0; s < states; ++s) values[s] = proto::fromQ16_16(proto::readI32(&v[s * 4]));
    core::robotGreedyPolicy(grid, rewards.data(), values.data(), proto::fromQ15(gammaQ15), policy.data());
    const core::DeterministicModel belief = {states, next.data(), beliefRewards.data()};
    return core::findPolicyCycle(belief, policy.data(), (h.rows / 2) * h.cols + h.cols / 2);
}

QString tablesText(const proto::HelloInfo& h, const std::vector<uint8_t>& r, const std::vector<uint8_t>& v) {
    QString text = QString("R (encoder counts per move: up down left right), %1x%2\n").arg(h.rows).arg(h.cols);
    for (int s = 0; s < h.rows * h.cols; ++s) {
        text += QString("  s%1").arg(s, -3);
        for (int a = 0; a < 4; ++a) text += QString(" %1").arg(proto::readI16(&r[(s * 4 + a) * 2]), 6);
        text += (s % h.cols == h.cols - 1) ? "\n" : "   |";
    }
    text += "V\n";
    for (int row = 0; row < h.rows; ++row) {
        for (int col = 0; col < h.cols; ++col)
            text += QString(" %1").arg(proto::readI32(&v[(row * h.cols + col) * 4]) / 65536.0, 10, 'f', 3);
        text += "\n";
    }
    return text;
}

std::vector<uint8_t> tableFromJson(const QJsonArray& list, proto::TableId table, size_t count) {
    if (static_cast<size_t>(list.size()) != count)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "the file has %1 elements of a table, the robot %2")
                .arg(list.size())
                .arg(count));
    std::vector<uint8_t> bytes(count * proto::tableElementSize(static_cast<uint8_t>(table)));
    for (size_t i = 0; i < count; ++i) {
        const double x = list[static_cast<int>(i)].toDouble();
        if (table == proto::TableId::Rewards) {
            if (x < -32768 || x > 32767 || x != std::floor(x))
                throw UsageError(QCoreApplication::translate("CrawlerLabCli", "a reward is not an int16"));
            proto::writeU16(&bytes[i * 2], static_cast<uint16_t>(static_cast<int16_t>(x)));
        } else {
            if (std::fabs(x) >= 32768)
                throw UsageError(QCoreApplication::translate("CrawlerLabCli", "a value is outside +-32768"));
            proto::writeU32(&bytes[i * 4], static_cast<uint32_t>(static_cast<int32_t>(std::llround(x * 65536.0))));
        }
    }
    return bytes;
}

proto::MessageType parameterType(const QString& name) {
    if (name == "gamma") return proto::MessageType::SetGamma;
    if (name == "epsilon") return proto::MessageType::SetEpsilon;
    if (name == "alpha") return proto::MessageType::SetAlpha;
    throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                 "set: unknown parameter \"%1\" (gamma, epsilon, alpha or algorithm)")
                         .arg(name));
}

void report(bool json, const QJsonObject& object, const QString& text, RobotLink& link) {
    if (json) {
        QJsonObject o = object;
        o["link"] = statsJson(link.stats());
        out(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) + "\n");
    } else {
        out(text);
    }
}

int run(RobotLink& link, const Arguments& a) {
    const QStringList& p = a.positional();
    const QString command = p[0];
    const bool json = a.has("json");
    const proto::HelloInfo h = link.hello();
    if (command == "hello") {
        report(json,
               {{"protocol", h.protocolVersion},
                {"firmware", QString("%1.%2.%3").arg(h.firmwareMajor).arg(h.firmwareMinor).arg(h.firmwarePatch)},
                {"rows", h.rows},
                {"cols", h.cols},
                {"capabilities", h.capabilities},
                {"max_payload", h.maxPayload}},
               QString("robot: protocol %1, firmware %2.%3.%4, grid %5x%6, capabilities 0x%7, max payload %8\n")
                   .arg(h.protocolVersion)
                   .arg(h.firmwareMajor)
                   .arg(h.firmwareMinor)
                   .arg(h.firmwarePatch)
                   .arg(h.rows)
                   .arg(h.cols)
                   .arg(h.capabilities, 4, 16, QChar('0'))
                   .arg(h.maxPayload),
               link);
    } else if (command == "status" || command == "set") {
        if (command == "set") {
            if (p.size() != 3)
                throw UsageError(QCoreApplication::translate("CrawlerLabCli", "set wants a name and a value"));
            if (p[1] == "algorithm") {
                const QString v = p[2];
                const bool q = v == "qlearning" || v == "q" || v == "1";
                if (!q && v != "value-iteration" && v != "vi" && v != "0")
                    throw UsageError(QCoreApplication::translate(
                        "CrawlerLabCli", "algorithm is value-iteration (vi, 0) or qlearning (q, 1)"));
                link.setAlgorithm(q ? proto::Algorithm::QLearning : proto::Algorithm::ValueIteration);
            } else if (p[1] == "exploration") {
                const QString v = p[2];
                if (v != "counter" && v != "epsilon-greedy")
                    throw UsageError(
                        QCoreApplication::translate("CrawlerLabCli", "exploration is counter or epsilon-greedy"));
                link.setExploration(v == "counter" ? proto::Exploration::Counter : proto::Exploration::EpsilonGreedy);
            } else if (p[1] == "seed") {
                bool ok = false;
                const qulonglong seed = p[2].toULongLong(&ok, 0);
                if (!ok || seed > 0xFFFFFFFFull)
                    throw UsageError(
                        QCoreApplication::translate("CrawlerLabCli", "seed wants a whole number from 0 to 4294967295"));
                link.setSeed(static_cast<uint32_t>(seed));
            } else {
                bool ok = false;
                const double x = p[2].toDouble(&ok);
                if (!ok || x < 0 || x > 1)
                    throw UsageError(
                        QCoreApplication::translate("CrawlerLabCli", "%1 wants a number in [0, 1]").arg(p[1]));
                link.setParameter(parameterType(p[1]), proto::toQ15(static_cast<float>(x)));
            }
        }
        // `set` reads the parameters back: what the robot reports is what it applied.
        const proto::StatusInfo s = link.status();
        report(json, statusJson(s),
               QString("%1, %2, %9, gamma %3, epsilon %4, alpha %5, counter %6, steps %7, state %8\n")
                   .arg(s.mode & proto::ModeWalking ? "walking" : "stopped")
                   .arg(s.algorithm == 1 ? "Q-learning" : "value iteration")
                   .arg(proto::fromQ15(s.gamma), 0, 'f', 4)
                   .arg(proto::fromQ15(s.epsilon), 0, 'f', 4)
                   .arg(proto::fromQ15(s.alpha), 0, 'f', 4)
                   .arg(s.counter)
                   .arg(s.steps)
                   .arg(s.state)
                   .arg(s.mode & proto::ModeCounterExploration ? "counter exploration" : "epsilon-greedy"),
               link);
    } else if (command == "start" || command == "stop" || command == "reset-counter") {
        link.simple(command == "start"  ? proto::MessageType::StartWalking
                    : command == "stop" ? proto::MessageType::StopWalking
                                        : proto::MessageType::ResetCounter);
        report(json, {{"ok", true}}, command + ": ok\n", link);
    } else if (command == "counter") {
        const int32_t c = link.readCounter();
        report(json, {{"counter", c}}, QString("counter %1\n").arg(c), link);
    } else if (command == "get") {
        const std::vector<uint8_t> r = link.readTable(proto::TableId::Rewards);
        const std::vector<uint8_t> v = link.readTable(proto::TableId::Values);
        const QJsonObject tables = tablesJson(h, r, v);
        if (a.has("out")) {
            QString reason;
            if (!writeFileAtomically(a.text("out"), QJsonDocument(tables).toJson(), &reason))
                throw UsageError(QCoreApplication::translate("CrawlerLabCli", "cannot write %1: %2").arg(a.text("out"), reason));
        }
        const core::PolicyCycle c = greedyCycle(h, r, v, link.status().gamma);
        QJsonObject result = tables;
        result["cycle_length"] = c.found ? c.length : 0;
        result["cycle_average"] = c.found ? c.averageReward : 0.0;
        report(json, result,
               tablesText(h, r, v) +
                   (c.found ? QString("greedy cycle from the start: %1 moves, %2 counts per move (on R)\n")
                                  .arg(c.length)
                                  .arg(c.averageReward, 0, 'f', 3)
                            : QString("greedy path from the start: no cycle\n")),
               link);
    } else if (command == "put") {
        if (p.size() != 2)
            throw UsageError(
                QCoreApplication::translate("CrawlerLabCli", "put wants a file (as written by get --out)"));
        QFile file(p[1]);
        if (!file.open(QIODevice::ReadOnly))
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "cannot read %1").arg(p[1]));
        const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
        if (!o.contains("rewards") && !o.contains("values"))
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "the file has no rewards or values"));
        const size_t states = static_cast<size_t>(h.rows) * h.cols;
        if (o.contains("rewards"))
            link.writeTable(proto::TableId::Rewards,
                            tableFromJson(o["rewards"].toArray(), proto::TableId::Rewards, states * 4));
        if (o.contains("values"))
            link.writeTable(proto::TableId::Values,
                            tableFromJson(o["values"].toArray(), proto::TableId::Values, states));
        report(json, {{"ok", true}}, "put: ok\n", link);
    } else if (command == "monitor") {
        const double seconds = a.number("seconds", 10, 0, 1e6);
        link.setTelemetry(true);
        QElapsedTimer clock;
        clock.start();
        proto::StepReport s;
        while (clock.elapsed() < seconds * 1000) {
            if (!link.nextTelemetry(s, static_cast<int>(std::max<qint64>(1, seconds * 1000 - clock.elapsed()))))
                continue;
            out(json ? QString::fromUtf8(QJsonDocument(QJsonObject{{"step", double(s.step)},
                                                                   {"state", s.state},
                                                                   {"action", s.action},
                                                                   {"next_state", s.nextState},
                                                                   {"reward", s.reward},
                                                                   {"counter", s.counter}})
                                             .toJson(QJsonDocument::Compact)) +
                           "\n"
                     : QString("step %1 state %2 action %3 -> %4 reward %5 counter %6\n")
                           .arg(s.step)
                           .arg(s.state)
                           .arg(s.action)
                           .arg(s.nextState)
                           .arg(s.reward)
                           .arg(s.counter));
        }
        link.setTelemetry(false);
    } else {
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "unknown robot command \"%1\"\n%2").arg(command, kRobotUsage));
    }
    return 0;
}

}  // namespace

int robotCommand(const QStringList& args) {
    const Arguments a(args, {"port", "baud", "retries", "timeout", "out", "seconds"}, {"json"});
    if (!a.has("port") || a.positional().isEmpty()) throw UsageError(kRobotUsage);
    robot::LinkOptions options;
    options.retries = static_cast<int>(a.integer("retries", options.retries, 0, 1000));
    options.baseTimeoutMs = static_cast<int>(a.integer("timeout", options.baseTimeoutMs, 1, 60000));
    robot::SerialTransport transport;
    if (!transport.open(a.text("port"), static_cast<int>(a.integer("baud", 19200, 300, 4000000)))) {
        err(QString("crawlerlab-cli robot: %1\n").arg(transport.error()));
        return 1;
    }
    RobotLink link(transport, options);
    int status = 1;
    try {
        status = run(link, a);
    } catch (const LinkError& e) {
        err(QString("crawlerlab-cli robot: %1\n").arg(QString::fromStdString(e.what())));
    }
    const robot::LinkStats s = link.stats();
    err(QString("link: frames good %1, bad %2, retried %3, naks %4; telemetry %5 (lost %6); %7 bytes/s\n")
            .arg(s.framesGood)
            .arg(s.framesBad)
            .arg(s.framesRetried)
            .arg(s.naks)
            .arg(s.telemetry)
            .arg(s.telemetryLost)
            .arg(s.bytesPerSecond(), 0, 'f', 0));
    return status;
}

}  // namespace crawlerlab::cli
