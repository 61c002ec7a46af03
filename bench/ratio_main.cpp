// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The main() of every CrawlerLab benchmark program. The machine the figures
// come from is shared and noisy, so absolute rates mean little on their own:
// this reporter prints the usual console table and then, for every benchmark,
// its rate divided by the rate of a baseline measured in the same run.
//
// Convention: a family whose name ends in "Baseline" is a baseline. A
// benchmark that reports bytes/s is compared with the bytes/s baseline of the
// same argument (falling back to the one without arguments); one that reports
// items/s with the items/s baseline; where a program has several, the one whose
// name without "Baseline" begins the benchmark's (BM_FramesBaseline for
// BM_FramesAtFullSpeed). With --benchmark_repetitions=N and
// --benchmark_enable_random_interleaving=true, repetition k of a benchmark and
// repetition k of its baseline run in the same round, so the ratio is taken per
// round and the table shows the median (and the range) over the rounds.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

struct Sample {
    int64_t round;
    double rate;
};

struct Series {
    int64_t family_index;
    int64_t instance_index;
    std::string family;
    std::string args;
    bool bytes;  // bytes/s rather than items/s
    std::vector<Sample> samples;
};

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string humanRate(double rate, bool bytes) {
    const char* unit = bytes ? "B/s" : "/s";
    const char* prefix[] = {"", "k", "M", "G", "T"};
    int i = 0;
    while (rate >= 1000 && i < 4) {
        rate /= 1000;
        ++i;
    }
    char text[64];
    std::snprintf(text, sizeof text, "%.3g %s%s", rate, prefix[i], unit);
    return text;
}

class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
            const auto bytes = run.counters.find("bytes_per_second");
            const auto items = run.counters.find("items_per_second");
            const bool isBytes = bytes != run.counters.end();
            if (!isBytes && items == run.counters.end()) continue;
            const std::string key = run.run_name.function_name + "/" + run.run_name.args;
            Series& s = series_[key];
            if (s.samples.empty()) {
                s.family_index = run.family_index;
                s.instance_index = run.per_family_instance_index;
                s.family = run.run_name.function_name;
                s.args = run.run_name.args;
                s.bytes = isBytes;
                order_.push_back(key);
            }
            s.samples.push_back({run.repetition_index, isBytes ? bytes->second.value : items->second.value});
        }
    }

    void Finalize() override {
        ConsoleReporter::Finalize();
        std::FILE* out = stdout;
        std::fflush(out);
        std::fprintf(out, "\n| benchmark | rate (median) | baseline | ratio (median) | ratio range | rounds |\n");
        std::fprintf(out, "|---|---:|---|---:|---:|---:|\n");
        // Registration order, not run order: random interleaving shuffles the latter.
        std::sort(order_.begin(), order_.end(), [this](const std::string& a, const std::string& b) {
            const Series& x = series_[a];
            const Series& y = series_[b];
            return x.family_index != y.family_index ? x.family_index < y.family_index
                                                    : x.instance_index < y.instance_index;
        });
        for (const std::string& key : order_) {
            const Series& s = series_[key];
            const Series* base = baselineFor(s);
            std::vector<double> rates;
            for (const Sample& x : s.samples) rates.push_back(x.rate);
            if (base == nullptr || base == &s) {
                // A filter can leave a benchmark without its baseline; say so rather than print a ratio.
                std::fprintf(out, "| %s | %s | %s | %s | | %zu |\n", key.c_str(),
                             humanRate(median(rates), s.bytes).c_str(), base ? "(baseline)" : "(none in this run)",
                             base ? "1" : "-", s.samples.size());
                continue;
            }
            // Pair round k with round k; without repetitions both have one sample.
            std::vector<double> ratios;
            for (const Sample& x : s.samples)
                for (const Sample& b : base->samples)
                    if (b.round == x.round && b.rate > 0) ratios.push_back(x.rate / b.rate);
            if (ratios.empty()) continue;
            const double lo = *std::min_element(ratios.begin(), ratios.end());
            const double hi = *std::max_element(ratios.begin(), ratios.end());
            std::fprintf(out, "| %s | %s | %s | %.3f | %.3f-%.3f | %zu |\n", key.c_str(),
                         humanRate(median(rates), s.bytes).c_str(), (base->family + "/" + base->args).c_str(),
                         median(ratios), lo, hi, ratios.size());
        }
        std::fflush(out);
    }

private:
    const Series* baselineFor(const Series& s) const {
        // A program with several baselines of one unit names each benchmark after its own: BM_FramesBaseline is
        // the baseline of BM_FramesAtFullSpeed. A baseline whose stem begins the benchmark's name comes first.
        const Series* named = nullptr;
        const Series* fallback = nullptr;
        for (const auto& entry : series_) {
            const Series& b = entry.second;
            if (!endsWith(b.family, "Baseline") || b.bytes != s.bytes) continue;
            const std::string stem = b.family.substr(0, b.family.size() - std::strlen("Baseline"));
            const bool ownStem = s.family.compare(0, stem.size(), stem) == 0;
            if (b.args == s.args && ownStem) return &b;
            if (b.args == s.args && !named) named = &b;
            if (b.args.empty() && (!fallback || ownStem)) fallback = &b;
        }
        return named ? named : fallback;
    }

    std::map<std::string, Series> series_;
    std::vector<std::string> order_;
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
