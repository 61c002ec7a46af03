// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Draws a CrawlerScene in the paper's x-z projection: the ground (and the
// snow line in snow), the body on its wheels, both arm links, the tip with
// its contact highlight, and the distance counter. One painter for the GUI's
// robot view and for headless PNG frames (crawlerlab-cli render).
#include <QColor>
#include <QFont>
#include <QList>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <QTransform>

#include "sdk/plugin/environment_animation.h"

namespace crawlerlab {

class CrawlerPainter {
public:
    /**
     * The colour of the grounded tip's highlight. Nothing else is painted in
     * it, so a test (or a student) can find the contact by its pixels.
     */
    static QColor contactColour() { return QColor(255, 0, 170); }

    /**
     * World (x forward, z up) to the pixels of `target`. The camera follows
     * the body: its rear wheels sit a fifth of the way in, the wheels' ground
     * level at 70% of the height, and the scale fits 1.5 extents across and
     * 1.1 extents up; a smaller target only scales the picture.
     */
    static QTransform worldToView(const CrawlerScene& scene, const QRectF& target);

    /**
     * Paints `scene` into `target`; `caption` (e.g. the surface and the step) goes under the counter.
     * `rulerOffset` is the ground's x where the scene's x is 0: a body far out (x = 1e15, beyond a float's
     * precision, where its corners collapse into one point) is posed near 0 and the ruler labelled with its x.
     */
    static void paint(QPainter& painter, const CrawlerScene& scene, const QRectF& target,
                      const QString& caption = QString(), double rulerOffset = 0);
    /** A multiple of every ruler spacing near `bodyX`: the `rulerOffset` that poses a body at `bodyX` near 0. */
    static double rulerOffsetFor(double bodyX, double extent);

    /**
     * The counter's two lines: the distance in encoder counts (the run's cumulative reward, the Distance
     * chart's quantity), and where the body is on the drawn ruler (another unit: not the counts).
     */
    static QString counterText(const CrawlerScene& scene);

    /** A ruler label under the ground: its text and where it is drawn. */
    struct RulerLabel {
        QRectF box;
        QString text;
    };
    /** The ruler's labels in `font`: whole, inside `target`, none touching the next. */
    static QList<RulerLabel> rulerLabels(const CrawlerScene& scene, const QRectF& target, double rulerOffset,
                                         const QFont& font);
    /** The ruler labels' pixel size for `target`: it follows a small view, capped in a tall one. */
    static int rulerFontPixels(const QRectF& target);

private:
    static void paintGround(QPainter& painter, const CrawlerScene& scene, const QRectF& target, const QTransform& view,
                            double rulerOffset);
    static void paintBody(QPainter& painter, const CrawlerScene& scene, const QTransform& view, double pixelsPerUnit);
    static void paintArm(QPainter& painter, const CrawlerScene& scene, const QTransform& view, double pixelsPerUnit);
    static void paintCounter(QPainter& painter, const CrawlerScene& scene, const QRectF& target,
                             const QString& caption);
};

}  // namespace crawlerlab
