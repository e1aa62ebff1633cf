// SPDX-License-Identifier: GPL-3.0-or-later
// Exports of the Design workspace: CSV, the canvas as PNG at twice the view's scale and as a
// true-scale SVG in millimetres, each plot alone at the chosen size, the firmware header.
#include "design/analysisplots.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "designworkspacefixture.h"

#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QFontMetrics>
#include <QImage>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace dextra;

TEST_F(DesignWorkspaceTest, ExportsWriteFiles)
{
    QTemporaryDir dir;
    const auto sizeOf = [](const QString &p) { return QFileInfo(p).size(); };
    ASSERT_TRUE(window->design()->exportTrajectoryCsv(dir.filePath(QStringLiteral("t.csv"))));
    ASSERT_TRUE(window->design()->exportSweepCsv(dir.filePath(QStringLiteral("s.csv"))));
    ASSERT_TRUE(window->design()->exportCanvasPng(dir.filePath(QStringLiteral("c.png"))));
    ASSERT_TRUE(window->design()->exportCanvasSvg(dir.filePath(QStringLiteral("c.svg"))));
    ASSERT_TRUE(window->design()->exportPlotPng(DesignWorkspace::Plot::Family, dir.filePath(QStringLiteral("p.png")),
                                                QSize(800, 500)));
    ASSERT_TRUE(window->design()->exportFirmwareHeader(dir.filePath(QStringLiteral("f.h"))))
        << messages.join(QLatin1Char('\n')).toStdString();
    for (const char *name : {"t.csv", "s.csv", "c.png", "c.svg", "p.png", "f.h"})
        EXPECT_GT(sizeOf(dir.filePath(QString::fromLatin1(name))), 100) << name;
    QFile svg(dir.filePath(QStringLiteral("c.svg")));
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    EXPECT_TRUE(svg.readAll().contains("<svg"));
}

namespace {

/// Darkest grey level (0 black … 255 white) in `rect` of `image`.
int darkestIn(const QImage &image, const QRect &rect)
{
    int darkest = 255;
    const QRect r = rect.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            darkest = std::min(darkest, qGray(image.pixel(x, y)));
    return darkest;
}

} // namespace

TEST_F(DesignWorkspaceTest, CanvasPngDrawsItsLabelsAtTheImageScale)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("c.png"));
    ASSERT_TRUE(window->design()->exportCanvasPng(path));
    const QImage image(path);
    const QSize view = canvas->viewport()->size();
    ASSERT_EQ(image.size(), view * 2);
    // "grid: mm" sits in the top-right corner of the view; in the 2× image it must be in the
    // top-right corner too, not half-way across (where a 1× layout puts it).
    QFont small = canvas->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    const int textWidth = QFontMetrics(small).horizontalAdvance(DesignCanvas::tr("grid: mm"));
    const QRect corner(image.width() - 2 * (textWidth + 12), 0, 2 * (textWidth + 12), 2 * (QFontMetrics(small).height() + 8));
    EXPECT_LT(darkestIn(image, corner), 0xb0) << "no label in the top-right corner of the 2× image";
    // The mm labels along the bottom edge are in the bottom strip.
    const QRect bottom(0, image.height() - 2 * (QFontMetrics(small).height() + 8), image.width(), 2 * (QFontMetrics(small).height() + 8));
    EXPECT_LT(darkestIn(image, bottom), 0xb0) << "no mm label along the bottom of the 2× image";
}

TEST_F(DesignWorkspaceTest, CanvasSvgIsTrueScaleInMillimetresWithoutHandles)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("c.svg"));
    ASSERT_TRUE(window->design()->exportCanvasSvg(path));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(file.readAll());
    const QRegularExpressionMatch size =
        QRegularExpression(QStringLiteral("<svg width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\"")).match(svg);
    ASSERT_TRUE(size.hasMatch()) << svg.left(400).toStdString();
    const QRegularExpressionMatch box =
        QRegularExpression(QStringLiteral("viewBox=\"([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)\"")).match(svg);
    ASSERT_TRUE(box.hasMatch());
    const double widthMm = size.captured(1).toDouble(), heightMm = size.captured(2).toDouble();
    const QRectF viewBox(box.captured(1).toDouble(), box.captured(2).toDouble(), box.captured(3).toDouble(),
                         box.captured(4).toDouble());
    // One user unit is one millimetre: the size in mm equals the view box.
    EXPECT_NEAR(widthMm, viewBox.width(), 1e-3 * widthMm);
    EXPECT_NEAR(heightMm, viewBox.height(), 1e-3 * heightMm);
    // The box frames the mechanism in millimetres: motor axis and pulley centre inside it.
    const Geometry &g = model->design().geometry;
    EXPECT_TRUE(viewBox.contains(QPointF(0, 0)));
    EXPECT_TRUE(viewBox.contains(QPointF(units::toMm(g.l), -units::toMm(g.h))));
    EXPECT_GT(viewBox.height(), units::toMm(g.h)) << "the whole height of the mechanism";
    EXPECT_LT(viewBox.height(), 2 * units::toMm(g.h)) << "and not the canvas' window onto it";
    EXPECT_FALSE(svg.contains(QStringLiteral("#1971c2"), Qt::CaseInsensitive)) << "drag handles are not exported";
}

TEST_F(DesignWorkspaceTest, EachPlotExportsTheChartAloneAtTheChosenSize)
{
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("family.png"));
    ASSERT_TRUE(window->design()->exportPlotPng(DesignWorkspace::Plot::Family, png, QSize(1200, 700)));
    const QImage image(png);
    EXPECT_EQ(image.size(), QSize(1200, 700));
    // The chart fills the image: its background reaches the corners (no spin box, no splitter).
    EXPECT_GT(qGray(image.pixel(2, 2)), 0xf0);
    const QString svgPath = dir.filePath(QStringLiteral("cost.svg"));
    ASSERT_TRUE(window->design()->exportPlotSvg(DesignWorkspace::Plot::Cost, svgPath));
    QFile svg(svgPath);
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    const QByteArray bytes = svg.readAll();
    EXPECT_TRUE(bytes.contains("<svg"));
    EXPECT_TRUE(bytes.contains(AnalysisPlots::tr("Cost J over the start angle").toUtf8()));
    EXPECT_FALSE(bytes.contains(AnalysisPlots::tr("Threshold cos φ").toUtf8()));
    EXPECT_FALSE(window->design()->exportPlotPng(DesignWorkspace::Plot::Range, dir.filePath(QStringLiteral("no/x.png")),
                                                 QSize(400, 300)));
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("no/x.png"))));
}
