#pragma once
// Small headless chart drawing for reports: line charts, horizontal bar charts and heatmaps as
// self-contained SVG strings (the heatmap's pixels are a PNG from OpenCV inside the SVG). Written
// here rather than taken from a plotting library because core must run without Qt Gui (QCustomPlot
// and Qt Charts need widgets) and the charts are few and simple; the SVG renders the same in a
// browser and through Qt Svg for the PDF.

#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace aubs::report {

// Okabe-Ito colours (distinguishable with colour-vision deficiencies), ground truth first in black.
QString seriesColour(int index);
inline const QString kGroundTruthColour = QStringLiteral("#222222");

struct LineSeries {
    QString name;
    QString colour;
    std::vector<double> x, y;
    bool dashed = false;
};

struct LineChart {
    QString title;
    QString xLabel, yLabel;
    std::vector<LineSeries> series;
    double width = 900, height = 240;
    std::optional<double> yMin, yMax;
};
// Draws every series decimated to its plot's pixel columns (decimateMinMax): the SVG's size
// depends on the chart's width, not on the recording's length.
QString lineChartSvg(const LineChart &chart);

// Min/max decimation: the points of (x, y) kept when drawn across `columns` pixel columns over
// [x0, x1]. Each column keeps its first, lowest, highest and last finite point in their order, so
// the line looks as the full one would and keeps every spike; a million samples become at most
// 4 x columns points. Non-finite y are left out (the line joins across them, as before). x is
// expected in increasing order (a column is one run of consecutive samples).
struct Polyline {
    std::vector<double> x, y;
};
Polyline decimateMinMax(const std::vector<double> &x, const std::vector<double> &y, double x0, double x1, int columns);

// The largest value of each of `bins` equal runs of columns (all of them when fewer): a heatmap of
// errors keeps its worst cells when a long recording is drawn in a few hundred pixels.
Eigen::MatrixXd maxPerColumnBin(const Eigen::MatrixXd &values, int bins);
// The bin of column c of cols when they are merged into bins (bins < cols): the one mapping.
inline Eigen::Index columnBin(Eigen::Index c, Eigen::Index cols, int bins)
{
    return c * bins / cols;
}

struct BarSeries {
    QString name;
    QString colour;
    std::vector<double> values;  // one per category; NaN draws no bar
};

struct BarChart {
    QString title;
    QString valueLabel;
    QStringList categories;  // one row each, top to bottom
    std::vector<BarSeries> series;
    double width = 370;
    std::optional<double> minValue, maxValue;  // default: data range including 0
};
QString barChartSvg(const BarChart &chart);

struct Heatmap {
    QString title;
    QStringList rows;          // row labels, top to bottom
    Eigen::MatrixXd values;    // rows x columns
    double xStart = 0, xEnd = 1;
    QString xLabel, valueLabel;
    double width = 900;
    double maxValue = 0;       // colour scale top; 0: the data maximum
};
// Columns beyond heatmapColumns are merged by maxPerColumnBin first (the largest stays).
QString heatmapSvg(const Heatmap &map);
// The pixel columns of a heatmap's plot: more time bins than this are not drawn.
int heatmapColumns(const Heatmap &map);

// Images are referred to by xlink:href alone (Qt Svg reads no other; browsers read both), once.
// A raster image (PNG, from OpenCV) inside an SVG, for figures that are pictures (video frames).
QString imageSvg(const std::vector<unsigned char> &png, int width, int height, const QString &title);

// Round tick positions covering [lo, hi], about count of them.
std::vector<double> niceTicks(double lo, double hi, int count = 5);
QString escapeXml(const QString &text);

}  // namespace aubs::report
