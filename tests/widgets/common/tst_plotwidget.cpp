// SPDX-License-Identifier: GPL-3.0-or-later
// PlotWidget's shaded bands (mean ± std, Fig. 9) and the speed-test panel that draws them:
// point pairing, non-finite input, ranges, the PNG export, and the panel's CSV/PNG exports.
#include "control/speedtestpanel.h"
#include "common/plotwidget.h"
#include "common/readouthost.h"

#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/transport.h"

#include <QApplication>
#include <QDir>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QGraphicsView>
#include <QLocale>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QVBoxLayout>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace dextra;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The colour a translucent fill gives on the plot's white background.
QColor overWhite(const QColor &c)
{
    const double a = c.alphaF();
    const auto mix = [a](int v) { return int(std::lround(v * a + 255 * (1 - a))); };
    return QColor(mix(c.red()), mix(c.green()), mix(c.blue()));
}

/// Pixels within `tolerance` (per channel) of `colour`.
int pixelsLike(const QImage &image, const QColor &colour, int tolerance = 6)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor p = image.pixelColor(x, y);
            if (std::abs(p.red() - colour.red()) <= tolerance && std::abs(p.green() - colour.green()) <= tolerance
                && std::abs(p.blue() - colour.blue()) <= tolerance)
                ++n;
        }
    return n;
}

/// A speed test on the simulated hand (virtual clock: fast and deterministic).
SpeedTestResult simulatedSpeedTest(int trials)
{
    SimTransport sim;
    EXPECT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = trials;
    o.flexSource = &sim.flexSource();
    auto r = runSpeedTest(bus, o);
    EXPECT_TRUE(r) << r.errorString().toStdString();
    return r ? *r : SpeedTestResult{};
}

} // namespace

TEST(PlotWidget, BandPairsItsCurvesAndDropsNonFinitePoints)
{
    PlotWidget plot;
    const int band = plot.addBand(QStringLiteral("band"), Qt::red);
    EXPECT_EQ(plot.bandCount(), 1);
    EXPECT_EQ(plot.seriesCount(), 0); // bands are numbered apart from series
    EXPECT_EQ(plot.bandFill(band).alpha() < 255, true);

    // Unequal lengths: the extra points of the longer curve are ignored.
    plot.setBandData(band, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, {{0, 1}, {1, 1}, {2, 1}});
    EXPECT_EQ(plot.bandLower(band).size(), 3);
    EXPECT_EQ(plot.bandUpper(band).size(), 3);

    // A pair with a NaN or an infinity anywhere is dropped as a pair; lower > upper is swapped.
    plot.setBandData(band, {{0, 0}, {1, kNaN}, {2, 0}, {kInf, 0}, {4, 2}},
                     {{0, 1}, {1, 1}, {2, -kInf}, {3, 1}, {4, 1}});
    const QList<QPointF> lo = plot.bandLower(band), hi = plot.bandUpper(band);
    ASSERT_EQ(lo.size(), 2);
    ASSERT_EQ(hi.size(), 2);
    EXPECT_EQ(lo[0], QPointF(0, 0));
    EXPECT_EQ(hi[0], QPointF(0, 1));
    EXPECT_EQ(lo[1], QPointF(4, 1));
    EXPECT_EQ(hi[1], QPointF(4, 2));

    // Empty and one-sided input: an empty band, no crash, and fitRanges/rendering still work.
    plot.setBandData(band, {}, {{0, 1}});
    EXPECT_TRUE(plot.bandLower(band).isEmpty());
    EXPECT_TRUE(plot.bandUpper(band).isEmpty());
    plot.setBandData(band, {}, {});
    plot.fitRanges();
    plot.resize(400, 300);
    EXPECT_FALSE(plot.toImage(1).isNull());
}

TEST(PlotWidget, BandIsFittedAndDrawnInThePngExport)
{
    PlotWidget plot;
    const QColor colour(0x1565c0);
    const int band = plot.addBand(QStringLiteral("mean ± std"), colour, false); // no legend swatch
    QList<QPointF> lo, hi;
    for (int i = 0; i <= 50; ++i) {
        lo.append({100.0 + i, 5.0});
        hi.append({100.0 + i, 8.0});
    }
    plot.setBandData(band, lo, hi);
    plot.resize(500, 350);
    plot.show();
    const QColor fill = overWhite(plot.bandFill(band));
    // Outside the default [0, 1] ranges the band is not on the plot …
    EXPECT_EQ(pixelsLike(plot.toImage(1), fill), 0);
    // … fitRanges() brings it in, and it covers a good part of the plot area.
    plot.fitRanges();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("band.png"));
    ASSERT_TRUE(plot.savePng(path));
    QImage image(path);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(pixelsLike(image, fill), image.width() * image.height() / 10);
    // A hidden band is not drawn.
    plot.setBandVisible(band, false);
    EXPECT_EQ(pixelsLike(plot.toImage(1), fill), 0);
    // A PNG that cannot be written leaves nothing behind.
    EXPECT_FALSE(plot.savePng(dir.filePath(QStringLiteral("missing/band.png"))));
}

TEST(SpeedTestPanel, DrawsMeanLinesOverStdBandsAndExportsThem)
{
    const SpeedTestResult r = simulatedSpeedTest(5);
    ASSERT_EQ(r.trials.size(), 5u);
    SpeedTestPanel panel;
    panel.resize(1000, 500);
    panel.show();
    panel.showResult(r);
    PlotWidget *plot = panel.plot();
    ASSERT_EQ(plot->bandCount(), 2);   // flexion, extension
    ASSERT_EQ(plot->seriesCount(), 2); // their means
    const std::vector<MeanStd> *bands[2] = {&r.flexionBand, &r.extensionBand};
    double widest = 0;
    for (int b = 0; b < 2; ++b) {
        const QList<QPointF> mean = plot->seriesData(b), lo = plot->bandLower(b), hi = plot->bandUpper(b);
        ASSERT_EQ(qsizetype(r.bandTime.size()), mean.size());
        ASSERT_EQ(lo.size(), mean.size());
        ASSERT_EQ(hi.size(), mean.size());
        for (qsizetype i = 0; i < mean.size(); ++i) {
            ASSERT_EQ(lo[i].x(), mean[i].x());
            ASSERT_EQ(hi[i].x(), mean[i].x());
            EXPECT_LE(lo[i].y(), mean[i].y()) << b << ' ' << i;
            EXPECT_LE(mean[i].y(), hi[i].y()) << b << ' ' << i;
            EXPECT_NEAR(hi[i].y() - lo[i].y(), 2 * (*bands[b])[std::size_t(i)].std, 1e-12);
            widest = std::max(widest, hi[i].y() - lo[i].y());
        }
        EXPECT_NEAR(mean.front().x(), 0, 1e-9); // ms since the command
        EXPECT_NEAR(mean.back().x(), r.bandTime.back() * 1000, 1e-9);
    }
    EXPECT_GT(widest, 0); // five trials vary a little: the band has a width somewhere

    // PNG export through the panel's button: a non-empty image with the bands' colour in it.
    QTemporaryDir dir;
    QString next;
    panel.setPathProvider([&next](const QString &) { return next; });
    QSignalSpy messages(&panel, &SpeedTestPanel::message);
    next = dir.filePath(QStringLiteral("fig9.png"));
    panel.findChild<QPushButton *>(QStringLiteral("exportSpeedTestPng"))->click();
    QImage image(next);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 100);
    EXPECT_GT(pixelsLike(image, overWhite(plot->bandFill(0)), 10), 0);
    EXPECT_GT(pixelsLike(image, overWhite(plot->bandFill(1)), 10), 0);

    // CSV export: written whole, or not at all (QSaveFile), and the old file is kept on error.
    next = dir.filePath(QStringLiteral("fig9.csv"));
    panel.findChild<QPushButton *>(QStringLiteral("exportSpeedTestCsv"))->click();
    QFile csv(next);
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
    const QByteArray text = csv.readAll();
    EXPECT_EQ(text, speedTestTable(r, outlierRuleText(r.timingResolution)));
    EXPECT_TRUE(text.contains("\nmean,"));
    EXPECT_TRUE(text.contains("time_ms,flexion_mean,flexion_std"));
    EXPECT_FALSE(text.contains("nan"));
    EXPECT_TRUE(text.endsWith('\n'));
    next = dir.filePath(QStringLiteral("no-such-folder/fig9.csv"));
    messages.clear();
    panel.findChild<QPushButton *>(QStringLiteral("exportSpeedTestCsv"))->click();
    ASSERT_EQ(messages.size(), 1);
    EXPECT_TRUE(messages[0][0].toString().contains(QStringLiteral("no-such-folder"))) << messages[0][0].toString().toStdString();
    EXPECT_FALSE(QFile::exists(next));
    // Writing onto a folder fails too; nothing but the two exports is left in the folder.
    next = dir.path();
    panel.findChild<QPushButton *>(QStringLiteral("exportSpeedTestCsv"))->click();
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);
}

TEST(PlotWidget, TickLabelsFollowTheLocale)
{
    const QLocale previous;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    {
        PlotWidget plot;
        const int s = plot.addSeries(QStringLiteral("cos φ"), Qt::blue, PlotWidget::Style::Thin);
        plot.setSeriesData(s, {{0, 0.82}, {0.5, 0.9}, {1, 0.97}});
        plot.fitRanges(0.05, PlotWidget::Fit::Tight);
        plot.resize(400, 300);
        plot.show();
        QApplication::processEvents();
        QStringList labels;
        auto *view = plot.findChild<QGraphicsView *>();
        ASSERT_TRUE(view);
        const auto items = view->scene()->items();
        for (QGraphicsItem *item : items)
            if (auto *text = dynamic_cast<QGraphicsTextItem *>(item))
                labels << text->toPlainText();
        EXPECT_TRUE(labels.join(QLatin1Char(' ')).contains(QStringLiteral("0,9"))) << labels.join(QLatin1Char(' ')).toStdString();
        EXPECT_FALSE(labels.join(QLatin1Char(' ')).contains(QStringLiteral("0.9"))) << labels.join(QLatin1Char(' ')).toStdString();
    }
    QLocale::setDefault(previous);
}

TEST(PlotWidget, LabelsDrawnFromPixmapsOnScreenStayVectorTextInTheSvg)
{
    PlotWidget plot;
    plot.setTitle(QStringLiteral("Cached title"));
    plot.setAxisTitles(QStringLiteral("angle axis"), QStringLiteral("value axis"));
    const int s = plot.addSeries(QStringLiteral("curve"), Qt::blue, PlotWidget::Style::Thin);
    plot.setSeriesData(s, {{0, 0.2}, {0.5, 0.6}, {1, 0.9}});
    plot.fitRanges(0.05, PlotWidget::Fit::Tight);
    plot.resize(400, 300);
    plot.show();
    auto *view = plot.findChild<QGraphicsView *>();
    ASSERT_TRUE(view);
    view->viewport()->repaint();
    QApplication::processEvents();

    // On screen the labels repaint from pixmaps of themselves (a drag only changes the curves)...
    int texts = 0;
    for (QGraphicsItem *item : view->scene()->items()) {
        if (item->type() == QGraphicsTextItem::Type && item->isVisible()) {
            ++texts;
            EXPECT_NE(item->cacheMode(), QGraphicsItem::NoCache) << static_cast<QGraphicsTextItem *>(item)->toPlainText().toStdString();
        }
    }
    EXPECT_GE(texts, 4);
    // ... and the picture on screen still shows them: dark pixels where the title is.
    const QImage shown = view->viewport()->grab().toImage();
    int dark = 0;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < shown.width(); ++x)
            dark += qGray(shown.pixel(x, y)) < 128;
    EXPECT_GT(dark, 20) << "the title is drawn";

    // An export draws every item itself: the SVG holds the words, not bitmaps of them.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("plot.svg"));
    ASSERT_TRUE(plot.saveSvg(path));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(f.readAll());
    EXPECT_TRUE(svg.contains(QStringLiteral("Cached title")));
    EXPECT_TRUE(svg.contains(QStringLiteral("angle axis")));
    EXPECT_FALSE(svg.contains(QStringLiteral("<image")));
}

namespace {

class LayoutRequests : public QObject
{
public:
    int count = 0;
    bool eventFilter(QObject *, QEvent *e) override
    {
        count += e->type() == QEvent::LayoutRequest;
        return false;
    }
};

} // namespace

TEST(ReadoutHost, LaysOutItsSurroundingsOnlyWhenTheTextNeedsAnotherSize)
{
    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    auto *label = new QLabel(QStringLiteral("θ_A0 90.00° · Δθ_A 16.00°\ncos φ0 0.9989"));
    label->setWordWrap(true);
    label->setObjectName(QStringLiteral("numbers"));
    auto *host = new ReadoutHost(label);
    layout->addWidget(host);
    layout->addStretch(1);
    window.setFixedSize(320, 400);
    window.show();
    QApplication::processEvents();
    ASSERT_EQ(host->label(), label);
    EXPECT_EQ(label->parentWidget(), host);
    EXPECT_EQ(label->geometry(), host->rect());
    const int twoLines = host->height();
    EXPECT_GE(twoLines, label->heightForWidth(host->width()));

    // Other numbers on as many lines: only the label repaints, nothing is laid out.
    LayoutRequests requests;
    window.installEventFilter(&requests);
    label->setText(QStringLiteral("θ_A0 91.50° · Δθ_A 15.75°\ncos φ0 0.9991"));
    QApplication::processEvents();
    QApplication::processEvents();
    EXPECT_EQ(requests.count, 0);
    EXPECT_EQ(host->height(), twoLines);

    // Two more lines: the layout runs and gives the label the room it needs, then takes it back.
    label->setText(QStringLiteral("one\ntwo\nthree\nfour"));
    QApplication::processEvents();
    QApplication::processEvents();
    EXPECT_GT(requests.count, 0);
    EXPECT_GT(host->height(), twoLines);
    EXPECT_EQ(label->height(), host->height());
    EXPECT_GE(label->height(), label->heightForWidth(label->width()));
    label->setText(QStringLiteral("one\ntwo"));
    QApplication::processEvents();
    QApplication::processEvents();
    EXPECT_EQ(host->height(), twoLines);

    // The host shows and hides with its label.
    label->hide();
    EXPECT_TRUE(host->isHidden());
    label->show();
    EXPECT_FALSE(host->isHidden());
}
