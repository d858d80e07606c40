// The report's SVG charts: well-formed, self-contained, with the ticks and labels asked for.

#include "core/report/svg_plot.h"

#include <QTest>
#include <QXmlStreamReader>
#include <algorithm>
#include <cmath>

using namespace aubs::report;

namespace {

// Counts elements by name; fails the test on malformed XML.
int count(const QString &svg, const QString &element)
{
    QXmlStreamReader xml(svg);
    int n = 0;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == element)
            ++n;
    if (xml.hasError())
        qWarning() << xml.errorString();
    return xml.hasError() ? -1 : n;
}

}  // namespace

class TestSvgPlot : public QObject {
    Q_OBJECT
private slots:
    void niceTicksAreRound()
    {
        const auto t = niceTicks(0, 1, 4);
        QCOMPARE(int(t.size()), 5);
        QCOMPARE(t[1], 0.25);
        const auto u = niceTicks(-0.33, 0.9, 5);
        QVERIFY(u.front() >= -0.33 - 1e-12 && u.back() <= 0.9 + 1e-12);
        QCOMPARE(niceTicks(3, 3).size(), size_t(6));  // an empty range still gets an axis
    }

    void lineChartHasOnePolylinePerSeries()
    {
        LineChart c;
        c.title = "jawOpen <&>";
        c.series.push_back({"ground truth", kGroundTruthColour, {0, 1, 2}, {0, 0.5, 0.2}});
        c.series.push_back({"GRU", seriesColour(0), {0, 1, 2}, {0.1, std::nan(""), 0.3}, true});
        const QString svg = lineChartSvg(c);
        QCOMPARE(count(svg, "polyline"), 2);
        QVERIFY(svg.contains("jawOpen &lt;&amp;&gt;"));
        QVERIFY(svg.contains("stroke-dasharray"));
    }

    // A million samples drawn in a chart a few hundred pixels wide: a bounded polyline that still
    // holds the one-sample spike and dip (min/max per pixel column), in time order.
    void decimationKeepsExtremesAndStaysBounded()
    {
        const size_t n = 1'000'000;
        std::vector<double> x(n), y(n);
        for (size_t i = 0; i < n; ++i) {
            x[i] = double(i) / 60.0;
            y[i] = 0.3 + 0.1 * std::sin(double(i) * 0.01);
        }
        y[123'457] = 0.95;
        y[876'543] = 0.01;
        const Polyline p = decimateMinMax(x, y, x.front(), x.back(), 1000);
        QVERIFY(p.x.size() <= 4000);
        QVERIFY(p.x.size() >= 1000);
        QCOMPARE(*std::max_element(p.y.begin(), p.y.end()), 0.95);
        QCOMPARE(*std::min_element(p.y.begin(), p.y.end()), 0.01);
        QVERIFY(std::is_sorted(p.x.begin(), p.x.end()));
        QCOMPARE(p.x.front(), x.front());
        QCOMPARE(p.x.back(), x.back());

        LineChart c;
        c.width = 560;
        c.series.push_back({"ground truth", kGroundTruthColour, x, y});
        const QString svg = lineChartSvg(c);
        QVERIFY2(svg.size() < 120'000, qPrintable(QString::number(svg.size())));
        QCOMPARE(count(svg, "polyline"), 1);
    }

    void shortSeriesAreDrawnWhole()
    {
        const Polyline p = decimateMinMax({0, 1, 2, 3}, {0.1, std::nan(""), 0.3, 0.2}, 0, 3, 1000);
        QCOMPARE(p.y, (std::vector<double>{0.1, 0.3, 0.2}));  // the NaN left out, nothing else
    }

    void heatmapBinsKeepTheLargestValue()
    {
        Eigen::MatrixXd v = Eigen::MatrixXd::Constant(2, 10, 0.1);
        v(1, 7) = 0.9;
        const Eigen::MatrixXd b = maxPerColumnBin(v, 5);
        QCOMPARE(b.cols(), Eigen::Index(5));
        QCOMPARE(b(1, 3), 0.9);
        QCOMPARE(b(0, 3), 0.1);
        QCOMPARE(maxPerColumnBin(v, 20).cols(), Eigen::Index(10));  // fewer columns than bins: unchanged

        Heatmap h;
        h.rows = {"a", "b"};
        h.values = Eigen::MatrixXd::Random(2, 200'000).cwiseAbs();
        QVERIFY(heatmapSvg(h).size() < 1'500'000);
    }

    void barChartTicksShowQuarterSteps()
    {
        BarChart b;
        b.categories = {"a", "b", "c"};
        b.series.push_back({"recall", seriesColour(0), {0.2, std::nan(""), 0.9}});
        b.minValue = 0;
        b.maxValue = 1;
        const QString svg = barChartSvg(b);
        QCOMPARE(count(svg, "rect") - 1, 2 + 1);  // background, two bars, one legend swatch
        QVERIFY(svg.contains(">0.25<") && svg.contains(">0.75<"));
    }

    void heatmapEmbedsItsPixels()
    {
        Heatmap h;
        h.rows = {"x", "y"};
        h.values = Eigen::MatrixXd::Random(2, 50).cwiseAbs();
        const QString svg = heatmapSvg(h);
        QCOMPARE(count(svg, "image"), 2);  // the map and its colour bar
        QVERIFY(svg.contains("data:image/png;base64,iVBOR"));  // PNG signature, inline
        QVERIFY(!svg.contains("http://www.w3.org/1999/xlink\"") || svg.count("http") == 2);  // only the namespaces
    }
};

QTEST_GUILESS_MAIN(TestSvgPlot)
#include "test_svg_plot.moc"
