// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `learn`: an agent learns on a world step by step, printing its progress and
// the learned cycle; optionally one CSV row per step.
#include <QJsonDocument>
#include <QSaveFile>
#include <QTextStream>
#include <deque>

#include "arguments.h"
#include "commands.h"
#include "learning_loop.h"
#include "world_text.h"

namespace crawlerlab::cli {

using namespace core;

namespace {
const QSet<QString> kLearnOptions = {"algorithm", "steps", "episodes", "epsilon", "alpha", "gamma", "seed", "csv",
                                     "window"};

Algorithm algorithmFrom(const Arguments& a) {
    const QString id = a.text("algorithm", "valueiteration");
    if (id == "valueiteration") return Algorithm::ValueIteration;
    if (id == "qlearning") return Algorithm::QLearning;
    if (id == "sarsa") return Algorithm::Sarsa;
    throw UsageError(QString("--algorithm: unknown algorithm \"%1\" (expected valueiteration, qlearning or sarsa)").arg(id));
}

// "crawler" and "crawler:NAME" are the reward-table crawler on a preset surface (flat by default).
QString worldSource(const QString& arg) {
    if (arg == "crawler") return "preset:flat";
    if (arg.startsWith("crawler:")) return "preset:" + arg.mid(8);
    return arg;
}

// The moving average of the last `window` rewards.
class MovingAverage {
public:
    explicit MovingAverage(int window) : window_(window) {}
    double add(double v) {
        values_.push_back(v);
        sum_ += v;
        if (static_cast<int>(values_.size()) > window_) {
            sum_ -= values_.front();
            values_.pop_front();
        }
        return sum_ / static_cast<double>(values_.size());
    }

private:
    int window_;
    std::deque<double> values_;
    double sum_ = 0;
};
}  // namespace

int learnCommand(const QStringList& args) {
    const Arguments a(args, kLearnOptions, {"json", "quiet"});
    if (a.positional().size() != 1) throw UsageError("expected exactly one WORLD (a file, preset:NAME or crawler:NAME)");
    if (a.has("steps") && a.has("episodes")) throw UsageError("give --steps or --episodes, not both");
    const World world = loadWorldOrThrow(worldSource(a.positional()[0]));
    LearnSettings settings;
    settings.algorithm = algorithmFrom(a);
    settings.gamma = static_cast<Value>(a.number("gamma", 0.9, 1e-9, 1));
    settings.epsilon = static_cast<Value>(a.number("epsilon", 0.1, 0, 1));
    settings.alpha = static_cast<Value>(a.number("alpha", 0.5, 1e-9, 1));
    settings.seed = static_cast<uint32_t>(a.integer("seed", 1, 0, 4294967295LL));
    const long long steps = a.integer("steps", 1000, 1, 1000000000LL);
    const long long episodes = a.integer("episodes", 0, 1, 100000000LL);
    const int window = static_cast<int>(a.integer("window", 50, 1, 1000000));
    const bool quiet = a.has("quiet") || a.has("json");

    QSaveFile csv(a.text("csv"));
    QTextStream csvOut(&csv);
    if (a.has("csv")) {
        if (!csv.open(QIODevice::WriteOnly | QIODevice::Text))
            throw UsageError(QString("--csv %1: %2").arg(a.text("csv"), csv.errorString()));
        csvOut << "step,row,col,action,reward,cumulative_reward,moving_average\n";
    }

    LearningLoop loop(world, settings);
    MovingAverage average(window);
    double cumulative = 0;
    const long long planned = episodes > 0 ? 0 : steps;
    const long long reportEvery = planned > 0 ? std::max(1LL, planned / 10) : 1000;
    const long long stepCap = episodes > 0 ? 1000000000LL : steps;
    while (loop.steps() < stepCap && (episodes == 0 || loop.episodes() < episodes)) {
        const StepRecord r = loop.step();
        cumulative += r.reward;
        const double moving = average.add(r.reward);
        if (a.has("csv"))
            csvOut << r.step << ',' << r.state / world.cols << ',' << r.state % world.cols << ','
                   << actionName(r.action) << ',' << r.reward << ',' << cumulative << ',' << moving << '\n';
        if (!quiet && r.step % reportEvery == 0) {
            const CycleReport c = loop.cycle();
            out(QString("step %1  episodes %2  moving-average reward %3  greedy cycle %4\n")
                    .arg(r.step, 7)
                    .arg(loop.episodes())
                    .arg(moving, 7, 'f', 4)
                    .arg(c.cycle.found ? QString("%1 steps, average %2").arg(c.cycle.length).arg(c.cycle.averageReward, 0, 'f', 4)
                                       : QString("none")));
        }
    }
    if (a.has("csv") && !csv.commit())
        throw UsageError(QString("--csv %1: %2").arg(a.text("csv"), csv.errorString()));

    const std::vector<Value> values = loop.values();
    const std::vector<ActionMask> policy = loop.policy();
    const CycleReport cycle = loop.cycle();
    if (a.has("json")) {
        QJsonObject o = policyJson(world, values.data(), policy.data(), cycle);
        o["steps"] = loop.steps();
        o["episodes"] = loop.episodes();
        o["total_reward"] = cumulative;
        out(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) + "\n");
    } else {
        if (!a.has("quiet")) out(valueTableText(world, values.data(), policy.data()));
        out(QString("after %1 steps (%2 episodes), total reward %3\nlearned cycle: %4\n")
                .arg(loop.steps())
                .arg(loop.episodes())
                .arg(cumulative, 0, 'f', 3)
                .arg(cycleText(world, cycle)));
    }
    return 0;
}

}  // namespace crawlerlab::cli
