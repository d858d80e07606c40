#include "core/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace aubs::report {

namespace {

constexpr double kFont = 12;
const QString kAxis = QStringLiteral("#555");
const QString kGrid = QStringLiteral("#e4e4e4");

QString num(double v)
{
    return QString::number(v, 'f', 1);
}

QString tickLabel(double v, double step)
{
    // Enough decimals to tell ticks apart exactly (a step of 0.25 needs two).
    int decimals = 0;
    while (decimals < 6 && std::abs(std::round(step * std::pow(10.0, decimals)) - step * std::pow(10.0, decimals)) > 1e-6)
        ++decimals;
    return QString::number(std::abs(v) < step * 1e-9 ? 0.0 : v, 'f', decimals);
}

QString header(double w, double h)
{
    return QStringLiteral("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
                          "viewBox=\"0 0 %1 %2\" width=\"%1\" height=\"%2\" font-family=\"Helvetica, Arial, sans-serif\" "
                          "font-size=\"%3\">\n<rect width=\"%1\" height=\"%2\" fill=\"white\"/>\n")
        .arg(num(w), num(h))
        .arg(kFont);
}

QString text(double x, double y, const QString &s, const QString &anchor = QStringLiteral("start"),
             const QString &extra = QString())
{
    return QStringLiteral("<text x=\"%1\" y=\"%2\" text-anchor=\"%3\" fill=\"#222\"%5>%4</text>\n")
        .arg(num(x), num(y), anchor, escapeXml(s), extra);
}

QString line(double x1, double y1, double x2, double y2, const QString &colour, double width = 1)
{
    return QStringLiteral("<line x1=\"%1\" y1=\"%2\" x2=\"%3\" y2=\"%4\" stroke=\"%5\" stroke-width=\"%6\"/>\n")
        .arg(num(x1), num(y1), num(x2), num(y2), colour)
        .arg(width);
}

// The legend across the top right: a swatch and a name per series.
QString legend(double right, double y, const std::vector<std::pair<QString, QString>> &entries)
{
    QString out;
    double x = right;
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
        const double w = 22 + 6.5 * it->first.size();
        x -= w + 10;
        out += QStringLiteral("<rect x=\"%1\" y=\"%2\" width=\"16\" height=\"4\" fill=\"%3\"/>\n").arg(num(x), num(y - 5), it->second);
        out += text(x + 20, y, it->first);
    }
    return out;
}

}  // namespace

QString seriesColour(int index)
{
    static const QStringList colours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};
    return colours[index % colours.size()];
}

QString escapeXml(const QString &s)
{
    return s.toHtmlEscaped();
}

std::vector<double> niceTicks(double lo, double hi, int count)
{
    if (!(hi > lo))
        hi = lo + 1;
    const double raw = (hi - lo) / std::max(1, count);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    std::vector<double> ticks;
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(t);
    return ticks;
}

Polyline decimateMinMax(const std::vector<double> &x, const std::vector<double> &y, double x0, double x1, int columns)
{
    Polyline out;
    const size_t n = std::min(x.size(), y.size());
    const bool reduce = columns > 0 && n > size_t(4) * size_t(columns) && x1 > x0;
    const double scale = reduce ? columns / (x1 - x0) : 0;
    auto keep = [&](size_t i) {
        out.x.push_back(x[i]);
        out.y.push_back(y[i]);
    };
    bool open = false;
    long long column = 0;
    size_t first = 0, last = 0, lo = 0, hi = 0;
    auto flush = [&] {
        // The extremes in their order in time, without repeating a point.
        const size_t a = std::min(lo, hi), b = std::max(lo, hi);
        keep(first);
        if (a != first)
            keep(a);
        if (b != a && b != first)
            keep(b);
        if (last != b && last != first)
            keep(last);
    };
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(y[i]) || !std::isfinite(x[i]))
            continue;
        if (!reduce) {
            keep(i);
            continue;
        }
        const long long c = std::min<long long>(columns - 1, (long long)(std::floor((x[i] - x0) * scale)));  // x1 in the last
        if (!open || c != column) {
            if (open)
                flush();
            open = true;
            column = c;
            first = last = lo = hi = i;
            continue;
        }
        last = i;
        if (y[i] < y[lo])
            lo = i;
        if (y[i] > y[hi])
            hi = i;
    }
    if (open)
        flush();
    return out;
}

Eigen::MatrixXd maxPerColumnBin(const Eigen::MatrixXd &values, int bins)
{
    const Eigen::Index cols = values.cols();
    if (bins <= 0 || cols <= bins)
        return values;
    Eigen::MatrixXd out = Eigen::MatrixXd::Constant(values.rows(), bins, -INFINITY);
    for (Eigen::Index c = 0; c < cols; ++c)
        out.col(columnBin(c, cols, bins)) = out.col(columnBin(c, cols, bins)).cwiseMax(values.col(c));
    return out;
}

QString lineChartSvg(const LineChart &c)
{
    const double left = 58, right = 14, top = 34, bottom = 40;
    const double pw = c.width - left - right, ph = c.height - top - bottom;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const LineSeries &s : c.series)
        for (size_t i = 0; i < s.x.size(); ++i)
            if (std::isfinite(s.y[i])) {
                x0 = std::min(x0, s.x[i]);
                x1 = std::max(x1, s.x[i]);
                y0 = std::min(y0, s.y[i]);
                y1 = std::max(y1, s.y[i]);
            }
    if (!std::isfinite(x0)) {
        x0 = y0 = 0;
        x1 = y1 = 1;
    }
    y0 = c.yMin.value_or(std::min(y0, 0.0));
    y1 = c.yMax.value_or(y1);
    if (!(y1 > y0))
        y1 = y0 + 1;
    if (!(x1 > x0))
        x1 = x0 + 1;
    const std::vector<double> yt = niceTicks(y0, y1, 4);
    y0 = std::min(y0, yt.front());
    y1 = std::max(y1, yt.back());
    auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
    auto py = [&](double y) { return top + (1 - (y - y0) / (y1 - y0)) * ph; };
    QString svg = header(c.width, c.height);
    svg += text(left, 18, c.title, QStringLiteral("start"), QStringLiteral(" font-weight=\"bold\""));
    const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    for (double t : yt) {
        svg += line(left, py(t), left + pw, py(t), kGrid);
        svg += text(left - 6, py(t) + 4, tickLabel(t, ystep), QStringLiteral("end"));
    }
    const std::vector<double> xt = niceTicks(x0, x1, 8);
    const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;
    for (double t : xt) {
        if (t < x0 - 1e-12 || t > x1 + 1e-12)
            continue;
        svg += line(px(t), top + ph, px(t), top + ph + 4, kAxis);
        svg += text(px(t), top + ph + 16, tickLabel(t, xstep), QStringLiteral("middle"));
    }
    svg += line(left, top + ph, left + pw, top + ph, kAxis);
    svg += line(left, top, left, top + ph, kAxis);
    svg += text(left + pw / 2, c.height - 6, c.xLabel, QStringLiteral("middle"));
    svg += text(14, top + ph / 2, c.yLabel, QStringLiteral("middle"),
                QStringLiteral(" transform=\"rotate(-90 14 %1)\"").arg(num(top + ph / 2)));
    std::vector<std::pair<QString, QString>> entries;
    // Two columns per CSS pixel: the PDF draws the charts at 2.5 times their size.
    const int columns = int(std::ceil(2 * pw));
    for (const LineSeries &s : c.series) {
        const Polyline shown = decimateMinMax(s.x, s.y, x0, x1, columns);
        QString points;
        points.reserve(int(shown.x.size()) * 14);
        for (size_t i = 0; i < shown.x.size(); ++i)
            points += num(px(shown.x[i])) + QLatin1Char(',') + num(py(shown.y[i])) + QLatin1Char(' ');
        svg += QStringLiteral("<polyline fill=\"none\" stroke=\"%1\" stroke-width=\"1.6\"%2 points=\"%3\"/>\n")
                   .arg(s.colour, s.dashed ? QStringLiteral(" stroke-dasharray=\"5 3\"") : QString(), points.trimmed());
        entries.emplace_back(s.name, s.colour);
    }
    svg += legend(c.width - right, 18, entries);
    return svg + QStringLiteral("</svg>\n");
}

QString barChartSvg(const BarChart &c)
{
    const double rowH = 13, left = 150, right = 40, top = 52, bottom = 34;
    const int n = int(c.categories.size()), ns = std::max<int>(1, int(c.series.size()));
    const double height = top + bottom + rowH * n;
    const double pw = c.width - left - right;
    double lo = 0, hi = 0;
    for (const BarSeries &s : c.series)
        for (double v : s.values)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    lo = c.minValue.value_or(lo);
    hi = c.maxValue.value_or(hi);
    if (!(hi > lo))
        hi = lo + 1;
    const std::vector<double> ticks = niceTicks(lo, hi, 4);
    lo = std::min(lo, ticks.front());
    hi = std::max(hi, ticks.back());
    auto px = [&](double v) { return left + (std::clamp(v, lo, hi) - lo) / (hi - lo) * pw; };
    QString svg = header(c.width, height);
    svg += text(8, 18, c.title, QStringLiteral("start"), QStringLiteral(" font-weight=\"bold\""));
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
    for (double t : ticks) {
        svg += line(px(t), top - 4, px(t), top + rowH * n, kGrid);
        svg += text(px(t), top + rowH * n + 15, tickLabel(t, step), QStringLiteral("middle"));
    }
    svg += text(left + pw / 2, height - 4, c.valueLabel, QStringLiteral("middle"));
    const double barH = (rowH - 3) / ns;
    for (int i = 0; i < n; ++i) {
        const double y = top + i * rowH;
        svg += text(left - 6, y + rowH - 3, c.categories[i], QStringLiteral("end"), QStringLiteral(" font-size=\"10.5\""));
        for (int s = 0; s < int(c.series.size()); ++s) {
            const double v = c.series[size_t(s)].values[size_t(i)];
            if (!std::isfinite(v))
                continue;
            const double a = px(std::min(0.0, v)), b = px(std::max(0.0, v));
            svg += QStringLiteral("<rect x=\"%1\" y=\"%2\" width=\"%3\" height=\"%4\" fill=\"%5\"><title>%6: %7</title></rect>\n")
                       .arg(num(a), num(y + 1.5 + s * barH), num(std::max(0.5, b - a)), num(barH), c.series[size_t(s)].colour,
                            escapeXml(c.categories[i]), QString::number(v, 'g', 4));
        }
    }
    svg += line(px(0), top - 4, px(0), top + rowH * n, kAxis);
    std::vector<std::pair<QString, QString>> entries;
    for (const BarSeries &s : c.series)
        entries.emplace_back(s.name, s.colour);
    svg += legend(c.width - right, 38, entries);
    return svg + QStringLiteral("</svg>\n");
}

QString imageSvg(const std::vector<unsigned char> &png, int width, int height, const QString &title)
{
    const double top = title.isEmpty() ? 0 : 26;
    QString svg = header(width, height + top);
    if (!title.isEmpty())
        svg += text(8, 18, title, QStringLiteral("start"), QStringLiteral(" font-weight=\"bold\""));
    const QString data = QStringLiteral("data:image/png;base64,") +
                         QString::fromLatin1(QByteArray(reinterpret_cast<const char *>(png.data()), qsizetype(png.size())).toBase64());
    svg += QStringLiteral("<image x=\"0\" y=\"%1\" width=\"%2\" height=\"%3\" xlink:href=\"%4\"/>\n")
               .arg(num(top))
               .arg(width)
               .arg(height)
               .arg(data);
    return svg + QStringLiteral("</svg>\n");
}

namespace {
constexpr double kHeatmapLeft = 150, kHeatmapRight = 70;
}

int heatmapColumns(const Heatmap &m)
{
    return std::max(1, int(std::ceil(m.width - kHeatmapLeft - kHeatmapRight)));
}

QString heatmapSvg(const Heatmap &m)
{
    const double left = kHeatmapLeft, right = kHeatmapRight, top = 34, bottom = 40, rowH = 11;
    const double pw = m.width - left - right;
    const Eigen::MatrixXd values = maxPerColumnBin(m.values, heatmapColumns(m));
    const int rows = int(values.rows()), cols = int(values.cols());
    const double ph = rowH * rows, height = top + ph + bottom;
    double maxV = m.maxValue;
    if (maxV <= 0)
        maxV = rows && cols ? values.maxCoeff() : 1.0;
    if (!(maxV > 0))
        maxV = 1;
    // One pixel per cell, in viridis.
    cv::Mat gray(std::max(1, rows), std::max(1, cols), CV_8UC1, cv::Scalar(0));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            gray.at<uchar>(r, c) = uchar(std::clamp(values(r, c) / maxV, 0.0, 1.0) * 255.0 + 0.5);
    cv::Mat colour, bar(256, 1, CV_8UC1), barColour;
    cv::applyColorMap(gray, colour, cv::COLORMAP_VIRIDIS);
    // Qt Svg (the PDF) ignores image-rendering and smooths an upscaled image, blurring cells
    // into their neighbours: the cells are enlarged here by whole pixels to about twice the
    // plot's size, so any renderer shows them sharp.
    const int rowScale = int(std::ceil(2 * rowH)), colScale = std::max(1, int(std::ceil(2 * pw / std::max(1, cols))));
    cv::resize(colour, colour, cv::Size(), colScale, rowScale, cv::INTER_NEAREST);
    for (int i = 0; i < 256; ++i)
        bar.at<uchar>(i, 0) = uchar(255 - i);
    cv::applyColorMap(bar, barColour, cv::COLORMAP_VIRIDIS);
    auto png = [](const cv::Mat &img) {
        std::vector<uchar> buf;
        // zlib's default strategy, not OpenCV's run-length one: the enlarged cells repeat each
        // row many times, and only the default finds the previous row to refer to (20x smaller).
        cv::imencode(".png", img, buf, {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_DEFAULT});
        return QStringLiteral("data:image/png;base64,") +
               QString::fromLatin1(QByteArray(reinterpret_cast<const char *>(buf.data()), qsizetype(buf.size())).toBase64());
    };
    QString svg = header(m.width, height);
    svg += text(8, 18, m.title, QStringLiteral("start"), QStringLiteral(" font-weight=\"bold\""));
    svg += QStringLiteral("<image x=\"%1\" y=\"%2\" width=\"%3\" height=\"%4\" preserveAspectRatio=\"none\" "
                          "style=\"image-rendering:pixelated\" xlink:href=\"%5\"/>\n")
               .arg(num(left), num(top), num(pw), num(ph), png(colour));
    for (int r = 0; r < rows; ++r)
        svg += text(left - 6, top + r * rowH + rowH - 2, m.rows[r], QStringLiteral("end"), QStringLiteral(" font-size=\"9.5\""));
    const std::vector<double> xt = niceTicks(m.xStart, m.xEnd, 8);
    const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;
    const double span = m.xEnd > m.xStart ? m.xEnd - m.xStart : 1;
    for (double t : xt) {
        if (t < m.xStart - 1e-12 || t > m.xEnd + 1e-12)
            continue;
        const double x = left + (t - m.xStart) / span * pw;
        svg += line(x, top + ph, x, top + ph + 4, kAxis);
        svg += text(x, top + ph + 16, tickLabel(t, xstep), QStringLiteral("middle"));
    }
    svg += text(left + pw / 2, height - 6, m.xLabel, QStringLiteral("middle"));
    // Colour bar with its scale.
    const double bx = left + pw + 14;
    svg += QStringLiteral("<image x=\"%1\" y=\"%2\" width=\"12\" height=\"%3\" preserveAspectRatio=\"none\" xlink:href=\"%4\"/>\n")
               .arg(num(bx), num(top), num(ph), png(barColour));
    const std::vector<double> vt = niceTicks(0, maxV, 4);
    const double vstep = vt.size() > 1 ? vt[1] - vt[0] : maxV;
    for (double t : vt)
        if (t <= maxV + 1e-12)
            svg += text(bx + 16, top + (1 - t / maxV) * ph + 4, tickLabel(t, vstep), QStringLiteral("start"),
                        QStringLiteral(" font-size=\"10\""));
    svg += text(bx + 6, top - 8, m.valueLabel, QStringLiteral("middle"), QStringLiteral(" font-size=\"10\""));
    return svg + QStringLiteral("</svg>\n");
}

}  // namespace aubs::report
