// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/painting/crawler_painter.h"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainterPath>
#include <QPen>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <vector>

namespace crawlerlab {

namespace {
const QColor kSky(246, 248, 252);
const QColor kCarpet(176, 112, 82);
const QColor kTable(214, 178, 122);
const QColor kHardGround(120, 112, 104);
const QColor kSnow(226, 236, 248);
const QColor kSnowLine(120, 160, 210);
const QColor kBody(70, 110, 160);
const QColor kWheel(40, 40, 40);
const QColor kArm(230, 140, 30);
const QColor kHand(60, 150, 80);
const QColor kJoint(30, 30, 30);
const QColor kText(20, 20, 20);

QPointF mapped(const QTransform& view, core::Point p) {
    return view.map(QPointF(p.x, p.z));
}

QColor groundColour(core::SurfaceKind kind) {
    switch (kind) {
    case core::SurfaceKind::Carpet: return kCarpet;
    case core::SurfaceKind::Table: return kTable;
    case core::SurfaceKind::Snow: return kHardGround;
    }
    return kCarpet;
}

// Tick spacing on the ground: 1, 2 or 5 times a power of ten, about a third of the robot's extent, so the
// ticks scroll visibly as the body moves while the camera follows it.
double tickSpacing(double extent) {
    const double rough = extent / 3;
    const double decade = std::pow(10.0, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * decade >= rough) return m * decade;
    return 10 * decade;
}

// The ground's ticks inside the view, left to right. Counted, not stepped: far out (a body at 1e18 units, as
// huge rewards drive it) x + spacing == x, and a loop stepping by the spacing would never end. A view that
// would need more ticks than a ruler can show gets none.
std::vector<double> tickPositions(const QTransform& view, const QRectF& target, double spacing) {
    constexpr double kMostTicks = 200;
    const QTransform inverse = view.inverted();
    const double firstX = std::floor(inverse.map(target.topLeft()).x() / spacing) * spacing;
    const double lastX = inverse.map(target.topRight()).x();
    const double count = std::floor((lastX - firstX) / spacing) + 1;
    std::vector<double> positions;
    if (!std::isfinite(count) || count < 1 || count > kMostTicks) return positions;
    for (int i = 0; i < static_cast<int>(count); ++i) {
        const double x = firstX + i * spacing;
        if (!positions.empty() && x <= positions.back()) break;  // the spacing is below the numbers' precision
        positions.push_back(x);
    }
    return positions;
}

// A point given in the body frame (origin at the rear wheels' ground point), placed with the pose's tilt.
QPointF bodyPoint(const core::CrawlerPose& pose, const QTransform& view, double bx, double bz) {
    const double length = std::hypot(pose.frontBottom.x - pose.rearWheel.x, pose.frontBottom.z - pose.rearWheel.z);
    const double ux = length > 0 ? (pose.frontBottom.x - pose.rearWheel.x) / length : 1;
    const double uz = length > 0 ? (pose.frontBottom.z - pose.rearWheel.z) / length : 0;
    return view.map(QPointF(pose.rearWheel.x + bx * ux - bz * uz, pose.rearWheel.z + bx * uz + bz * ux));
}
}  // namespace

QTransform CrawlerPainter::worldToView(const CrawlerScene& scene, const QRectF& target) {
    const double extent = scene.extent > 0 ? scene.extent : 1;
    const double scale = std::min(target.width() / (1.5 * extent), target.height() / (1.1 * extent));
    const double originX = target.left() + 0.2 * target.width() - scene.pose.bodyX * scale;
    const double originY = target.top() + 0.7 * target.height();
    return QTransform(scale, 0, 0, -scale, originX, originY);
}

double CrawlerPainter::rulerOffsetFor(double bodyX, double extent) {
    // A power of ten above a thousand extents: a multiple of any tick spacing (tickSpacing), and far enough from
    // the body that it moves on without a jump for a thousand lengths. Below it the body is posed where it is.
    if (!std::isfinite(bodyX) || !(extent > 0)) return 0;
    const double period = std::pow(10.0, std::ceil(std::log10(1000 * extent)));
    return std::fabs(bodyX) < period ? 0 : std::floor(bodyX / period) * period;
}

void CrawlerPainter::paint(QPainter& painter, const CrawlerScene& scene, const QRectF& target, const QString& caption,
                           double rulerOffset) {
    painter.save();
    painter.setClipRect(target);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.fillRect(target, kSky);
    const QTransform view = worldToView(scene, target);
    const double pixelsPerUnit = view.m11();
    paintGround(painter, scene, target, view, rulerOffset);
    paintBody(painter, scene, view, pixelsPerUnit);
    paintArm(painter, scene, view, pixelsPerUnit);
    paintCounter(painter, scene, target, caption);
    painter.restore();
}

void CrawlerPainter::paintGround(QPainter& painter, const CrawlerScene& scene, const QRectF& target,
                                 const QTransform& view, double rulerOffset) {
    const double groundY = view.map(QPointF(0, scene.groundZ())).y();
    painter.fillRect(QRectF(target.left(), groundY, target.width(), target.bottom() - groundY),
                     groundColour(scene.surface));
    if (scene.surface == core::SurfaceKind::Snow) {
        // The wheels ride on the snow; the tip sinks through it to the hard ground below.
        const double snowY = view.map(QPointF(0, 0)).y();
        painter.fillRect(QRectF(target.left(), snowY, target.width(), groundY - snowY), kSnow);
        painter.setPen(QPen(kSnowLine, 1.5, Qt::DashLine));
        painter.drawLine(QPointF(target.left(), snowY), QPointF(target.right(), snowY));
    }
    painter.setPen(QPen(kJoint, 2));
    painter.drawLine(QPointF(target.left(), groundY), QPointF(target.right(), groundY));

    // Distance ticks, so the travel shows although the camera follows the body.
    for (double x : tickPositions(view, target, tickSpacing(scene.extent))) {
        const double px = view.map(QPointF(x, 0)).x();
        painter.setPen(QPen(kJoint, 1));
        painter.drawLine(QPointF(px, groundY), QPointF(px, groundY + 6));
    }
    QFont font = painter.font();
    font.setPixelSize(rulerFontPixels(target));
    painter.setFont(font);
    painter.setPen(Qt::white);
    for (const RulerLabel& label : rulerLabels(scene, target, rulerOffset, font))
        painter.drawText(label.box, Qt::AlignLeft | Qt::AlignVCenter, label.text);
}

int CrawlerPainter::rulerFontPixels(const QRectF& target) {
    // A little smaller than the counter's caption and capped alike: a tall dock must not blow the numbers up.
    return std::clamp(static_cast<int>(target.height() / 30), 9, 13);
}

QList<CrawlerPainter::RulerLabel> CrawlerPainter::rulerLabels(const CrawlerScene& scene, const QRectF& target,
                                                              double rulerOffset, const QFont& font) {
    const QTransform view = worldToView(scene, target);
    const double groundY = view.map(QPointF(0, scene.groundZ())).y();
    const QFontMetricsF metrics(font);
    const QLocale locale;
    QList<RulerLabel> labels;
    double freeFrom = target.left();
    for (double x : tickPositions(view, target, tickSpacing(scene.extent))) {
        const double px = view.map(QPointF(x, 0)).x();
        // Grouped digits as everywhere else (110,919,600); a label that would touch its neighbour or run out
        // of the view is left out rather than drawn cut or over another: the ticks still show the spacing.
        const QString text = locale.toString(x + rulerOffset + 0.0, 'f', 0);
        const QRectF box(px + 3, groundY + 7, metrics.horizontalAdvance(text), metrics.height());
        if (box.left() < freeFrom || box.right() > target.right() - 2 || box.bottom() > target.bottom()) continue;
        labels.append({box, text});
        freeFrom = box.right() + metrics.horizontalAdvance(QLatin1Char('0')) * 2;
    }
    return labels;
}

void CrawlerPainter::paintBody(QPainter& painter, const CrawlerScene& scene, const QTransform& view,
                               double pixelsPerUnit) {
    const core::CrawlerPose& p = scene.pose;
    QPolygonF outline;
    outline << mapped(view, p.rearWheel) << mapped(view, p.frontBottom) << mapped(view, p.frontTop)
            << mapped(view, p.rearTop);
    painter.setPen(QPen(kJoint, 1.5));
    painter.setBrush(kBody);
    painter.drawPolygon(outline);

    // Wheels at the bottom corners: the body rests on both until the tip pushes its nose up about the rear one.
    const double radius = 0.2 * scene.bodyHeight;
    const double length = std::hypot(p.frontBottom.x - p.rearWheel.x, p.frontBottom.z - p.rearWheel.z);
    painter.setBrush(kWheel);
    for (double along : {0.0, length}) {
        const QPointF centre = bodyPoint(p, view, along, radius);
        painter.drawEllipse(centre, radius * pixelsPerUnit, radius * pixelsPerUnit);
    }
}

void CrawlerPainter::paintArm(QPainter& painter, const CrawlerScene& scene, const QTransform& view,
                              double pixelsPerUnit) {
    const core::CrawlerPose& p = scene.pose;
    const double width = std::max(3.0, 0.06 * scene.bodyHeight * pixelsPerUnit);
    painter.setPen(QPen(kArm, width, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(mapped(view, p.mount), mapped(view, p.elbow));
    painter.setPen(QPen(kHand, width, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(mapped(view, p.elbow), mapped(view, p.tip));
    painter.setPen(Qt::NoPen);
    painter.setBrush(kJoint);
    for (const core::Point& joint : {p.mount, p.elbow}) painter.drawEllipse(mapped(view, joint), width, width);

    const QPointF tip = mapped(view, p.tip);
    if (p.contact) {
        // The contact point: drawn solid, without blending, so its colour is exact in the middle.
        const double radius = std::max(5.0, 0.12 * scene.bodyHeight * pixelsPerUnit);
        painter.setBrush(contactColour());
        painter.setPen(QPen(kJoint, 1));
        painter.drawEllipse(tip, radius, radius);
    } else {
        painter.setBrush(Qt::white);
        painter.setPen(QPen(kJoint, 1.5));
        painter.drawEllipse(tip, width * 0.8, width * 0.8);
    }
}

QString CrawlerPainter::counterText(const CrawlerScene& scene) {
    // + 0.0 turns a rounded -0 into 0: a counter never shows "-0". The body's x is in the ruler's units, which
    // are not the counts (the reward-table crawler moves 12 of them for a count): each number says what it is.
    const double bodyX = std::round(scene.distance * 10) / 10 + 0.0, counts = std::round(scene.counts) + 0.0;
    return QCoreApplication::translate("CrawlerPainter", "distance %L1 counts").arg(counts, 0, 'f', 0) +
           QLatin1Char('\n') + QCoreApplication::translate("CrawlerPainter", "body at x = %L1").arg(bodyX, 0, 'f', 1);
}

void CrawlerPainter::paintCounter(QPainter& painter, const CrawlerScene& scene, const QRectF& target,
                                  const QString& caption) {
    QFont font = painter.font();
    // Grows with a small view, not past a caption's size in a large one (a dock alone on the screen).
    font.setPixelSize(std::clamp(static_cast<int>(target.height() / 20), 10, 16));
    font.setBold(true);
    painter.setFont(font);
    painter.setPen(kText);
    const QRectF box = target.adjusted(10, 8, -10, -8);
    const QStringList lines = counterText(scene).split(QLatin1Char('\n'));
    painter.drawText(box, Qt::AlignLeft | Qt::AlignTop, lines.value(0));
    // The body's place and the caption in plain type under the counter: the count is what the class compares.
    font.setBold(false);
    painter.setFont(font);
    const QString second = caption.isEmpty() ? lines.value(1) : caption + QStringLiteral("   ") + lines.value(1);
    painter.drawText(box.adjusted(0, font.pixelSize() * 1.4, 0, 0), Qt::AlignLeft | Qt::AlignTop, second);
}

}  // namespace crawlerlab
