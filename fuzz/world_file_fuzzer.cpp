// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Fuzz target: a world file's bytes through parseWorld(), as loadWorld() reads
// a file. Besides crashes and sanitizer reports it checks what the format
// promises: a failure is one line naming the source; a loaded world is
// consistent, and saving it (worldToJson) and loading that gives an equal
// world and the same text again.
#include <QByteArray>
#include <QString>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_targets.h"
#include "sdk/world_file.h"

namespace {

const QString kSource = QStringLiteral("fuzz.world.json");

// A few bytes can declare the largest world (1024 x 1024); saving and reloading that takes some 10 s of CPU
// under the sanitizers, which libFuzzer would report as a hang. Such worlds are parsed and checked, but
// only those up to 256 x 256 are also saved and reloaded.
const int kRoundTripStates = 256 * 256;

[[noreturn]] void fail(const char* what, const QString& detail) {
    std::fprintf(stderr, "world_file_fuzzer: %s: %s\n", what, detail.toUtf8().constData());
    std::abort();
}

void checkConsistent(const crawlerlab::World& w) {
    const size_t states = static_cast<size_t>(w.rows) * static_cast<size_t>(w.cols);
    if (w.rows < 1 || w.cols < 1) fail("a loaded world has no cells", QString::number(w.rows));
    if (w.cells.size() != states || w.rewards.size() != states * crawlerlab::core::kActionCount)
        fail("a loaded world's tables do not match its size", QString::number(w.cells.size()));
    if (!w.arrive.empty() && w.arrive.size() != states) fail("arrive has the wrong size", QString());
    if (!w.wind.empty() && w.wind.size() != static_cast<size_t>(w.cols)) fail("wind has the wrong size", QString());
    if (w.start < 0 || static_cast<size_t>(w.start) >= states) fail("the start is off the grid", QString());
    if (w.cells[static_cast<size_t>(w.start)] == crawlerlab::core::CellKind::Wall)
        fail("the start is a wall", QString());
    for (const auto& jump : w.jumps)
        if (jump.from < 0 || static_cast<size_t>(jump.from) >= states || jump.to < 0 ||
            static_cast<size_t>(jump.to) >= states)
            fail("a jump leaves the grid", QString());
}

}  // namespace

void crawlerlab::fuzz::worldFileOneInput(const uint8_t* data, size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QString error;
    const std::optional<crawlerlab::World> world = crawlerlab::parseWorld(bytes, kSource, &error);
    if (!world) {
        if (error.isEmpty()) fail("parseWorld() failed without an error message", QString());
        if (!error.startsWith(kSource)) fail("the error does not name the file", error);
        if (error.contains(QLatin1Char('\n')) || error.contains(QLatin1Char('\r')))
            fail("the error is not one line", error);
        return;
    }
    if (!error.isEmpty()) fail("parseWorld() succeeded but left an error", error);
    checkConsistent(*world);
    if (world->stateCount() > kRoundTripStates) return;
    // Save and reload: the canonical text must read back as the same world, and be a fixed point.
    const QByteArray saved = crawlerlab::worldToJson(*world);
    const std::optional<crawlerlab::World> reread = crawlerlab::parseWorld(saved, kSource, &error);
    if (!reread) fail("a loaded world's saved text does not load", error);
    if (*reread != *world) fail("a loaded world saves and reloads different", QString::fromUtf8(saved));
    if (crawlerlab::worldToJson(*reread) != saved) fail("saving the reloaded world gives other text", QString());
}

CRAWLERLAB_FUZZ_ENTRY(crawlerlab::fuzz::worldFileOneInput)
