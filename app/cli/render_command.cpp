// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `render`: value iteration solves a crawler environment's model, the robot follows the greedy gait from
// the start, and the painter draws every step as interpolated PNG frames (and optionally a contact sheet
// of one round of the cycle, PNG, SVG or PDF), headless.
#include <QCoreApplication>
#include <QDir>
#include <QPainter>
#include <QTextStream>
#include <memory>

#include "app/export/picture_export.h"
#include "arguments.h"
#include "commands.h"
#include "plugin_setup.h"
#include "sdk/atomic_save.h"
#include "sdk/number_text.h"
#include "sdk/painting/crawler_painter.h"
#include "sdk/planning.h"
#include "world_text.h"

namespace crawlerlab::cli {

using namespace core;

namespace {
// docs/cli.md, `render`: the most frames --frames writes (--steps times --frames-per-step).
const int kMaxFrames = 6000;

const QSet<QString> kRenderOptions = {"frames", "steps", "gamma", "frames-per-step", "size", "sheet", "seed"};

QSize parseSize(const QString& text) {
    const QStringList parts = text.split('x');
    long long w = 0, h = 0;
    const bool okW = parts.size() == 2 && readWholeNumber(parts[0], &w);
    const bool okH = parts.size() == 2 && readWholeNumber(parts[1], &h);
    if (!okW || !okH || w < 64 || h < 48 || w > 8192 || h > 8192)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "--size: expected WxH between 64x48 and 8192x8192, got \"%1\"")
                .arg(text));
    return QSize(static_cast<int>(w), static_cast<int>(h));
}

QString cellText(const World& world, StateId s) {
    return QString("(%1,%2)").arg(s / world.cols).arg(s % world.cols);
}

// Every picture goes through the one exporter, so a sheet is PNG, SVG or PDF by its suffix, saved atomically.
void savePicture(const QString& path, const QSize& size, const PaintPicture& paint, const QString& title) {
    QString error;
    if (!exportPicture(path, size, paint, &error, title))
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "cannot write %1").arg(error));
}

// One tile per step of one round of the cycle, the pose halfway through each move (where contact shows).
void writeSheet(const QString& path, const World& world, const EnvironmentAnimation& animation,
                const CycleReport& cycle, const QSize& tile, const QString& title) {
    const int n = static_cast<int>(cycle.states.size());
    const int columns = std::min(n, 5), rows = (n + columns - 1) / columns;
    const QSize sheet(tile.width() * columns, tile.height() * rows);
    savePicture(
        path, sheet,
        [&](QPainter& painter, const QRectF& target) {
            painter.fillRect(target, Qt::white);
            painter.translate(target.topLeft());
            painter.scale(target.width() / sheet.width(), target.height() / sheet.height());
            double bodyX = 0;
            for (int i = 0; i < n; ++i) {
                const StateId s = cycle.states[i];
                const int a = cycle.actions[i];
                const QRectF cell(QPointF((i % columns) * tile.width(), (i / columns) * tile.height()), QSizeF(tile));
                CrawlerPainter::paint(
                    painter, animation.scene(s, a, bodyX, 0.5), cell,
                    QString("%1  %2/%3  %4 %5").arg(title).arg(i + 1).arg(n).arg(cellText(world, s), actionName(a)));
                bodyX += animation.displacement(s, a);
            }
        },
        title);
}

// The greedy gait from the start, `perStep` frames per step (t = 0, 1/K, ...), and frames.csv saying what
// each frame shows: the state, the move, and where the model has the tip and whether it touches the ground.
void writeFrames(const QString& dir, Environment& environment, const PlanReport& plan, int steps, int perStep,
                 const QSize& size, const QString& title) {
    const World& world = *environment.model();
    const EnvironmentAnimation& animation = *environment.animation();
    QString error;
    QStringList made;
    if (!makeFolder(dir, &error, &made)) throw RunFailure(QStringLiteral("--frames ") + error);
    // A folder made here that a full disk left empty goes again.
    double bodyX = 0;
    int frame = 0;
    try {
        QByteArray manifest;
        QTextStream csv(&manifest, QIODevice::WriteOnly);
        csv << "frame,step,row,col,action,t,body_x,tip_x,tip_z,contact\n";
        StateId s = environment.reset();
        for (int step = 0; step < steps; ++step) {
            const int action = firstAction(plan.policy[s]);
            if (action < 0) break;
            for (int k = 0; k < perStep; ++k) {
                const double t = static_cast<double>(k) / perStep;
                const CrawlerScene scene = animation.scene(s, action, bodyX, t);
                const QString caption = QString("%1  step %2/%3  %4 %5")
                                            .arg(title)
                                            .arg(step + 1)
                                            .arg(steps)
                                            .arg(cellText(world, s), actionName(action));
                const QString name = QString("frame-%1.png").arg(++frame, 4, 10, QChar('0'));
                savePicture(
                    QDir(dir).filePath(name), size,
                    [&](QPainter& painter, const QRectF& target) {
                        CrawlerPainter::paint(painter, scene, target, caption);
                    },
                    caption);
                csv << frame << ',' << step << ',' << s / world.cols << ',' << s % world.cols << ','
                    << actionName(action) << ',' << t << ',' << scene.pose.bodyX << ',' << scene.pose.tip.x << ','
                    << scene.pose.tip.z << ',' << (scene.pose.contact ? 1 : 0) << '\n';
            }
            bodyX += animation.displacement(s, action);
            s = environment.step(s, action).next;
        }
        csv.flush();
        QString reason;
        if (!writeFileAtomically(QDir(dir).filePath("frames.csv"), manifest, &reason))
            throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "--frames: %1: %2")
                                 .arg(QDir(dir).filePath("frames.csv"), reason));
    } catch (...) {
        removeEmptyFolders(made);
        throw;
    }
    out(QString("%1 frames in %2, body x %3 after %4 steps\n").arg(frame).arg(dir).arg(bodyX, 0, 'f', 1).arg(steps));
}
}  // namespace

int renderCommand(const QStringList& args) {
    const Arguments a(args, kRenderOptions, {});
    if (a.positional().size() != 1)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "expected exactly one WORLD, e.g. crawler:carpet"));
    if (!a.has("frames") && !a.has("sheet"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "give --frames DIR and/or --sheet FILE"));
    // The frames are a folder of PNG files and a manifest: no single stream can hold them.
    if (a.text("frames") == QLatin1String("-"))
        throw UsageError(QCoreApplication::translate(
            "CrawlerLabCli", "--frames -: the frames are a folder of PNG files, not one output; give a folder"));
    if (a.has("sheet") && pictureFormatOf(a.text("sheet")) == PictureFormat::Unknown)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--sheet %1: give a .png, .svg or .pdf file")
                             .arg(a.text("sheet")));
    const int steps = static_cast<int>(a.integer("steps", 40, 1, 100000));
    const int perStep = static_cast<int>(a.integer("frames-per-step", 4, 1, 240));
    // Each frame is a picture file (some 20 kB at 640x360): a slip in --steps must not fill the disk.
    if (a.has("frames") && static_cast<long long>(steps) * perStep > kMaxFrames)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--frames: %1 steps of %2 frames are %3 frames, more than the "
                                                     "%4 it writes at most; give fewer --steps or --frames-per-step")
                             .arg(steps)
                             .arg(perStep)
                             .arg(static_cast<long long>(steps) * perStep)
                             .arg(kMaxFrames));
    const QSize size = parseSize(a.text("size", "640x360"));
    PlannerOptions planner;
    planner.gamma = static_cast<Value>(a.number("gamma", 0.9, 1e-9, 0.999999));

    PluginSetup plugins;
    const QString source = a.positional()[0];
    std::unique_ptr<Environment> environment =
        plugins.environment(source, static_cast<uint32_t>(a.integer("seed", 1, 0, 4294967295LL)));
    const EnvironmentAnimation* animation = environment->animation();
    if (!animation || !environment->model())
        throw UsageError(QCoreApplication::translate(
                             "CrawlerLabCli", "%1 has no robot to draw (try crawler:carpet, table, snow or cs188)")
                             .arg(source));
    const World& world = *environment->model();
    const PlanReport plan = planWorld(world, planner);
    if (!plan.cycle.cycle.found)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "%1: the greedy policy has no cycle").arg(source));
    const QString title = source.mid(source.indexOf(':') + 1);

    if (a.has("sheet")) writeSheet(a.text("sheet"), world, *animation, plan.cycle, size, title);
    if (a.has("frames")) writeFrames(a.text("frames"), *environment, plan, steps, perStep, size, title);
    out(QString("gait (gamma %1): %2\n").arg(planner.gamma).arg(cycleText(world, plan.cycle)));
    return 0;
}

}  // namespace crawlerlab::cli
