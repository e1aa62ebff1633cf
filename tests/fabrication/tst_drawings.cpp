// SPDX-License-Identifier: GPL-3.0-or-later
// The DXF read back with dxflib and the SVG with an XML reader: the same circles and distances.
#include "dextra/formats/file.h"
#include "dextra/fabrication/drawings.h"

#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;
using namespace dextra::fabrication;

namespace {

struct DxfRead : DL_CreationAdapter
{
    struct Entity
    {
        std::string layer;
        Circle circle;
    };
    std::vector<Entity> circles;
    std::vector<std::vector<OutlineVertex>> polylines;
    std::vector<int> closedFlags;

    void addCircle(const DL_CircleData &d) override { circles.push_back({getAttributes().getLayer(), {{d.cx, d.cy}, d.radius}}); }
    void addPolyline(const DL_PolylineData &d) override
    {
        polylines.emplace_back();
        closedFlags.push_back(d.flags);
    }
    void addVertex(const DL_VertexData &d) override { polylines.back().push_back({{d.x, d.y}, d.bulge}); }
};

Provenance testProvenance()
{
    return provenanceFor(DesignDocument{}, QStringLiteral("table3"), QDateTime(QDate(2026, 1, 2), QTime(3, 4, 5), Qt::UTC));
}

Parts tableIIIParts()
{
    Result<Parts> parts = makeParts(Geometry{});
    EXPECT_TRUE(parts) << parts.errorString().toStdString();
    return parts.value();
}

double distance(Point a, Point b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

} // namespace

TEST(Drawings, DxfReadBackHasTheSameCirclesAndDistances)
{
    const Parts parts = tableIIIParts();
    Result<QByteArray> dxf = dxfParts(parts, testProvenance());
    ASSERT_TRUE(dxf) << dxf.errorString().toStdString();
    EXPECT_EQ(findProvenance(dxf.value()), testProvenance());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("parts.dxf"));
    ASSERT_TRUE(writeFileAtomically(path, dxf.value()));
    DxfRead read;
    DL_Dxf in;
    ASSERT_TRUE(in.in(path.toStdString(), &read));

    // Every hole and mark, in order: plate then lever (moved by leverLayoutX).
    std::vector<std::pair<std::string, Circle>> expected;
    for (const Circle &c : parts.plate.holes)
        expected.push_back({kCutLayer, c});
    for (const Circle &c : parts.plate.marks)
        expected.push_back({kMarkLayer, c});
    for (Circle c : parts.lever.holes) {
        c.centre.x += parts.leverLayoutX;
        expected.push_back({kCutLayer, c});
    }
    ASSERT_EQ(read.circles.size(), expected.size());
    std::size_t plateCount = parts.plate.holes.size() + parts.plate.marks.size();
    std::vector<DxfRead::Entity> plateCircles(read.circles.begin(), read.circles.begin() + long(plateCount));
    std::vector<DxfRead::Entity> leverCircles(read.circles.begin() + long(plateCount), read.circles.end());
    for (const auto &[layer, c] : expected) {
        const bool found = std::any_of(read.circles.begin(), read.circles.end(), [&](const DxfRead::Entity &e) {
            return e.layer == layer && distance(e.circle.centre, c.centre) < 1e-9 && std::abs(e.circle.radius - c.radius) < 1e-9;
        });
        EXPECT_TRUE(found) << layer << " circle at (" << c.centre.x << ", " << c.centre.y << ") r " << c.radius;
    }
    // Distances as designed: hub centre to the anchor hole R_A, motor axis to the guide (L, H).
    EXPECT_NEAR(distance(leverCircles.at(0).circle.centre, leverCircles.at(1).circle.centre), 112.6, 1e-9);
    EXPECT_NEAR(plateCircles.back().circle.centre.x - plateCircles.front().circle.centre.x, 6.9, 1e-9);
    EXPECT_NEAR(plateCircles.back().circle.centre.y - plateCircles.front().circle.centre.y, 123.3, 1e-9);

    // The outlines, closed, with their bulges (the arcs exact).
    ASSERT_EQ(read.polylines.size(), 2u);
    EXPECT_EQ(read.closedFlags[1] & 1, 1);
    ASSERT_EQ(read.polylines[1].size(), parts.lever.outline.size());
    for (std::size_t i = 0; i < parts.lever.outline.size(); ++i) {
        EXPECT_NEAR(read.polylines[1][i].p.x, parts.lever.outline[i].p.x + parts.leverLayoutX, 1e-9);
        EXPECT_NEAR(read.polylines[1][i].p.y, parts.lever.outline[i].p.y, 1e-9);
        EXPECT_NEAR(read.polylines[1][i].bulge, parts.lever.outline[i].bulge, 1e-9);
    }
    EXPECT_TRUE(dxf.value().contains("$INSUNITS\n 70\n4")) << "millimetres";
}

TEST(Drawings, SvgIsTrueScaleWithTheSameHoles)
{
    const Parts parts = tableIIIParts();
    const QByteArray svg = svgParts(parts, testProvenance());
    EXPECT_EQ(findProvenance(svg), testProvenance());
    QXmlStreamReader r(svg);
    std::vector<Circle> circles;
    double width = 0, viewWidth = 0;
    int paths = 0;
    while (!r.atEnd()) {
        if (r.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto a = r.attributes();
        if (r.name() == QLatin1String("svg")) {
            EXPECT_TRUE(a.value(QLatin1String("width")).endsWith(QLatin1String("mm")));
            width = a.value(QLatin1String("width")).chopped(2).toDouble();
            viewWidth = a.value(QLatin1String("viewBox")).toString().split(QLatin1Char(' ')).at(2).toDouble();
        } else if (r.name() == QLatin1String("circle")) {
            circles.push_back({{a.value(QLatin1String("cx")).toDouble(), -a.value(QLatin1String("cy")).toDouble()},
                               a.value(QLatin1String("r")).toDouble()});
        } else if (r.name() == QLatin1String("path")) {
            ++paths;
        }
    }
    ASSERT_FALSE(r.hasError()) << r.errorString().toStdString();
    EXPECT_EQ(paths, 2);
    EXPECT_GT(width, 0);
    EXPECT_DOUBLE_EQ(width, viewWidth); // one user unit = 1 mm
    const std::size_t expected = parts.plate.holes.size() + parts.plate.marks.size() + parts.lever.holes.size();
    ASSERT_EQ(circles.size(), expected);
    const Circle anchor = *std::find_if(circles.begin(), circles.end(), [&](const Circle &c) {
        return std::abs(c.radius - parts.geometry.anchorHole / 2) < 1e-12;
    });
    EXPECT_NEAR(anchor.centre.x - parts.leverLayoutX, 112.6, 1e-9);
    EXPECT_NEAR(anchor.centre.y, 0, 1e-9);
}
