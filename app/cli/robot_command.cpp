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
#include <algorithm>
#include <cmath>
#include <csignal>
#include <optional>

#include "arguments.h"
#include "commands.h"
#include "core/robot_gait.h"
#include "robot_servos.h"
#include "robot_table_file.h"
#include "robotlink/robot_link.h"
#include "robotlink/serial_transport.h"
#include "robotlink/table_json.h"
#include "sdk/atomic_save.h"
#include "sdk/number_text.h"

namespace crawlerlab::cli {

namespace {

namespace proto = core::protocol;
using robot::LinkError;
using robot::RobotLink;

const char* const kRobotUsage =
    "robot --port P [--baud B] [--retries N] [--timeout MS] [--json] COMMAND, COMMAND one of hello, status, start,\n"
    "stop, get [--out FILE], put FILE, set gamma|epsilon|alpha|algorithm|exploration|seed VALUE, counter,\n"
    "reset-counter, monitor [--seconds N], servos";

// The signal that stopped `monitor` (Ctrl-C, kill, a closed pipe), 0 while none came: the loop ends, the robot's
// telemetry is switched off (left on, it would fill every later session with frames), then the signal is raised
// again, so that the exit status still says what stopped the program.
volatile std::sig_atomic_t monitorStoppedBy = 0;
extern "C" void onMonitorSignal(int signal) {
    monitorStoppedBy = signal;
}
constexpr int kMonitorSignals[] = {SIGINT, SIGTERM, SIGPIPE};
void (*previousHandlers[3])(int) = {};  // as the program had them (SIGPIPE may be ignored: then EPIPE, exit 1)
bool monitorHandlersSet = false;

void catchMonitorSignals() {
    for (int i = 0; i < 3; ++i) previousHandlers[i] = std::signal(kMonitorSignals[i], onMonitorSignal);
    monitorHandlersSet = true;
}

// The handlers as they were, and the signal that came raised again under them.
void restoreMonitorSignals() {
    if (!monitorHandlersSet) return;
    for (int i = 0; i < 3; ++i) std::signal(kMonitorSignals[i], previousHandlers[i]);
    monitorHandlersSet = false;
    if (monitorStoppedBy) std::raise(monitorStoppedBy);
}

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

// `set NAME VALUE`'s value as Q1.15: a number in [0, 1]; "nan", "inf" or text are refused, not sent as 0.
uint16_t parameterValue(const QString& name, const QString& text) {
    double x = 0;
    QString why;
    const std::optional<uint16_t> q15 = readDecimal(text, &x) ? robot::parameterToQ15(x, &why) : std::nullopt;
    if (!q15)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "%1 wants a number in [0, 1], got \"%2\"").arg(name, text));
    // The robot refuses a γ that is 1 in Q1.15 (0.99999 rounds to it): its values would grow without bound on
    // its never-ending task. Said here, instead of its bare "refused: OutOfRange".
    if (name == QLatin1String("gamma") && *q15 >= proto::kQ15One)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "gamma must be below 1 on the robot (at most 0.99997), got "
                                                     "\"%1\": at 1 its values grow without bound")
                             .arg(text));
    return *q15;
}

proto::MessageType parameterType(const QString& name) {
    if (name == "gamma") return proto::MessageType::SetGamma;
    if (name == "epsilon") return proto::MessageType::SetEpsilon;
    if (name == "alpha") return proto::MessageType::SetAlpha;
    throw UsageError(
        QCoreApplication::translate(
            "CrawlerLabCli", "set: unknown parameter \"%1\" (gamma, epsilon, alpha, algorithm, exploration or seed)")
            .arg(name));
}

proto::Algorithm algorithmValue(const QString& v) {
    if (v == "qlearning" || v == "q" || v == "1") return proto::Algorithm::QLearning;
    if (v == "value-iteration" || v == "vi" || v == "0") return proto::Algorithm::ValueIteration;
    throw UsageError(
        QCoreApplication::translate("CrawlerLabCli", "algorithm is value-iteration (vi, 0) or qlearning (q, 1)"));
}

proto::Exploration explorationValue(const QString& v) {
    if (v == "counter") return proto::Exploration::Counter;
    if (v == "epsilon-greedy") return proto::Exploration::EpsilonGreedy;
    throw UsageError(QCoreApplication::translate("CrawlerLabCli", "exploration is counter or epsilon-greedy"));
}

uint32_t seedValue(const QString& v) {
    long long seed = 0;
    if (!readWholeNumber(v, &seed) || seed < 0 || seed > 0xFFFFFFFFll)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "seed wants a whole number from 0 to 4294967295"));
    return static_cast<uint32_t>(seed);
}

void report(bool json, const QJsonObject& object, void (*print)(const QString&), const QString& text, RobotLink& link) {
    if (json) {
        QJsonObject o = object;
        o["link"] = statsJson(link.stats());
        print(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) + "\n");
    } else {
        print(text);
    }
}

void report(bool json, const QJsonObject& object, const QString& text, RobotLink& link) {
    report(json, object, out, text, link);
}

int run(RobotLink& link, const Arguments& a, const std::optional<TableFile>& put) {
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
                {"max_payload", h.maxPayload},
                // A kind this host does not know is its number: a script can still tell one robot from another.
                {"robot_kind", robot::isKnownRobotKind(h.robotKind)
                                   ? QJsonValue(QString::fromStdString(robot::robotKindName(h.robotKind)))
                                   : QJsonValue(h.robotKind)}},
               QString("robot: protocol %1, firmware %2.%3.%4, grid %5x%6, capabilities 0x%7, max payload %8, "
                       "kind %9\n")
                   .arg(h.protocolVersion)
                   .arg(h.firmwareMajor)
                   .arg(h.firmwareMinor)
                   .arg(h.firmwarePatch)
                   .arg(h.rows)
                   .arg(h.cols)
                   .arg(h.capabilities, 4, 16, QChar('0'))
                   .arg(h.maxPayload)
                   .arg(QString::fromStdString(robot::robotKindName(h.robotKind))),
               link);
    } else if (command == "status" || command == "set") {
        if (command == "set") {
            if (p.size() != 3)
                throw UsageError(QCoreApplication::translate("CrawlerLabCli", "set wants a name and a value"));
            if (p[1] == "algorithm") {
                link.setAlgorithm(algorithmValue(p[2]));
            } else if (p[1] == "exploration") {
                link.setExploration(explorationValue(p[2]));
            } else if (p[1] == "seed") {
                link.setSeed(seedValue(p[2]));
            } else {
                link.setParameter(parameterType(p[1]), parameterValue(p[1], p[2]));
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
        const QJsonObject tables = robot::tablesToJson(h.rows, h.cols, r, v);
        // `--out -`: the tables are the whole of standard output, and the report goes to standard error.
        const bool toStdout = a.text("out") == QLatin1String("-");
        if (toStdout) {
            out(QString::fromUtf8(QJsonDocument(tables).toJson()));
        } else if (a.has("out")) {
            QString reason;
            if (!writeFileAtomically(a.text("out"), QJsonDocument(tables).toJson(), &reason))
                throw RunFailure(
                    QCoreApplication::translate("CrawlerLabCli", "cannot write %1: %2").arg(a.text("out"), reason));
        }
        const core::PolicyCycle c = greedyCycle(h, r, v, link.status().gamma);
        QJsonObject result = tables;
        result["cycle_length"] = c.found ? c.length : 0;
        result["cycle_average"] = c.found ? c.averageReward : 0.0;
        report(json, result, toStdout ? err : out,
               tablesText(h, r, v) +
                   (c.found ? QString("greedy cycle from the start: %1 moves, %2 counts per move (on R)\n")
                                  .arg(c.length)
                                  .arg(c.averageReward, 0, 'f', 3)
                            : QString("greedy path from the start: no cycle\n")),
               link);
    } else if (command == "put") {
        const TableFile& t = *put;
        checkAgainstRobot(t, h);
        if (t.rewards) link.writeTable(proto::TableId::Rewards, *t.rewards);
        if (t.values) link.writeTable(proto::TableId::Values, *t.values);
        report(json, {{"ok", true}}, "put: ok\n", link);
    } else if (command == "servos") {
        if (!(h.capabilities & proto::CapServoBus)) {
            // Only the prototype has servos that cannot answer; another robot runs firmware that does not ask.
            const bool prototype = h.robotKind == static_cast<uint8_t>(proto::RobotKind::Prototype);
            throw LinkError(LinkError::Kind::Nak,
                            "servos: this robot (" + robot::robotKindName(h.robotKind) +
                                (prototype ? ") has no servo bus: its hobby servos say nothing back"
                                           : ") does not report its servos (firmware without capability 0x0040)"),
                            static_cast<uint8_t>(proto::ErrorCode::Unsupported));
        }
        const robot::ServoStatus s = link.servoStatus();
        report(json, servosJson(s), servosText(s), link);
    } else if (command == "monitor") {
        const double seconds = a.number("seconds", 10, 0, 1e6);
        catchMonitorSignals();
        link.setTelemetry(true);
        QElapsedTimer clock;
        clock.start();
        proto::StepReport s;
        while (clock.elapsed() < seconds * 1000 && !monitorStoppedBy && !outputError) {
            // A lab robot's fault reports come while it makes no steps: wait in short slices to print them.
            const bool step =
                link.nextTelemetry(s, static_cast<int>(std::clamp<qint64>(seconds * 1000 - clock.elapsed(), 1, 200)));
            for (robot::ServoStatus fault; link.nextServoFault(fault);)
                out(json ? QString::fromUtf8(QJsonDocument(QJsonObject{{"servo_fault", servosJson(fault)}})
                                                 .toJson(QJsonDocument::Compact)) +
                               "\n"
                         : servoFaultLine(fault));
            if (!step) continue;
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

const QSet<QString> kLinkOptions = {"port", "baud", "retries", "timeout", "out", "seconds"};
const QStringList kRobotCommands = {"hello", "status",  "start",   "stop",          "get",   "put",
                                    "set",   "counter", "monitor", "reset-counter", "servos"};

// Where the command word stands in `args` (after the link options, `robot --port P flash`), -1 when none does.
int commandIndex(const QStringList& args) {
    for (int i = 0; i < args.size(); ++i) {
        if (!args[i].startsWith(QLatin1String("--"))) return i;
        if (!args[i].contains(QLatin1Char('=')) && kLinkOptions.contains(args[i].mid(2))) ++i;  // its value
    }
    return -1;
}

}  // namespace

int robotCommand(const QStringList& args) {
    // flash talks to a programmer, not to the robot's radio: its own options (--port is the programmer's).
    const int at = commandIndex(args);
    if (at >= 0 && args[at] == QLatin1String("flash")) {
        QStringList flashArgs = args;
        flashArgs.removeAt(at);
        return robotFlashCommand(flashArgs);
    }
    const Arguments a(args, kLinkOptions, {"json"});
    if (!a.has("port") || a.positional().isEmpty()) throw UsageError(kRobotUsage);
    // An unknown command is a usage error before the port is opened (a missing port is a run-time failure).
    if (!kRobotCommands.contains(a.positional()[0]))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "unknown robot command \"%1\"\n%2")
                             .arg(a.positional()[0], kRobotUsage));
    robot::LinkOptions options;
    options.retries = static_cast<int>(a.integer("retries", options.retries, 0, 1000));
    options.baseTimeoutMs = static_cast<int>(a.integer("timeout", options.baseTimeoutMs, 1, 60000));
    // What can be checked without the robot is checked first: a bad value or file never reaches it.
    const QStringList& p = a.positional();
    // Words after the command would be ignored (`stop start` runs only stop): only set and put take any.
    const int words = p[0] == "set" ? 3 : p[0] == "put" ? 2 : 1;
    if (p.size() > words)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: unexpected argument \"%2\"\n%3")
                             .arg(p[0], p[words], kRobotUsage));
    std::optional<TableFile> put;
    if (p[0] == "set" && p.size() == 3) {
        if (p[1] == "algorithm") {
            algorithmValue(p[2]);
        } else if (p[1] == "exploration") {
            explorationValue(p[2]);
        } else if (p[1] == "seed") {
            seedValue(p[2]);
        } else {
            parameterType(p[1]);
            parameterValue(p[1], p[2]);
        }
    }
    if (p[0] == "put") {
        if (p.size() != 2)
            throw UsageError(
                QCoreApplication::translate("CrawlerLabCli", "put wants a file (as written by get --out)"));
        put = readTableFile(p[1]);
    }
    robot::SerialTransport transport;
    if (!transport.open(a.text("port"), static_cast<int>(a.integer("baud", 19200, 300, 4000000)))) {
        err(QString("crawlerlab-cli robot: %1\n").arg(transport.error()));
        return 1;
    }
    RobotLink link(transport, options);
    int status = 1;
    try {
        status = run(link, a, put);
    } catch (const LinkError& e) {
        err(QString("crawlerlab-cli robot: %1\n").arg(QString::fromStdString(e.what())));
    }
    restoreMonitorSignals();  // after monitor switched the telemetry off (or could not)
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
