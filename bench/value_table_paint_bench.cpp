// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The value table's paint time for a large world against a small one, in the same run (docs/performance.md,
// "A large world"): ValueTableView::paintTable into a 640x480 image, as a window of that size paints it.
//   BM_PaintSmallTable  the crawler's 5x5 table: every cell with its number and arrows (the baseline)
//   BM_PaintLargeTable  a 400x400 world: cells of one pixel, drawn as the picture of their colours
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <random>

#include "app/gui/run/value_table_view.h"
#include "sdk/world.h"

namespace {

using namespace crawlerlab;

void ensureApplication() {
    static int argc = 1;
    static char name[] = "crawlerlab_bench_table_paint";
    static char* argv[] = {name, nullptr};
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication app(argc, argv);
}

void paintTableOf(benchmark::State& state, int side) {
    ensureApplication();
    const World world = World::blank(side, side);
    RunSnapshot snapshot;
    std::mt19937 random(20261218);
    std::uniform_real_distribution<float> value(-10, 10);
    const size_t states = static_cast<size_t>(side * side);
    for (size_t s = 0; s < states; ++s) {
        snapshot.agent.values.push_back(value(random));
        snapshot.agent.policy.push_back(static_cast<core::ActionMask>(1u << (s % core::kActionCount)));
    }
    gui::ValueTableView view;
    view.resize(640, 480);
    view.showSnapshot(snapshot, &world, side, side);
    QImage image(640, 480, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        QPainter painter(&image);
        view.paintTable(painter, QSizeF(image.size()));
        painter.end();
        benchmark::DoNotOptimize(image.constBits());
    }
}

void BM_PaintSmallTable(benchmark::State& state) {
    paintTableOf(state, 5);
}
void BM_PaintLargeTable(benchmark::State& state) {
    paintTableOf(state, 400);
}

}  // namespace

BENCHMARK(BM_PaintSmallTable)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaintLargeTable)->Unit(benchmark::kMillisecond);
