#include "widgets/curves/column_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace aubs {

namespace {

// Linear map from plot coordinates to pixels along one axis (the curves never use log axes).
struct LinearMap {
    double origin, pixel0, scale;
    explicit LinearMap(const QCPAxis *axis)
    {
        const QCPRange r = axis->range();
        origin = r.lower;
        pixel0 = axis->coordToPixel(r.lower);
        scale = (axis->coordToPixel(r.upper) - pixel0) / r.size();
    }
    // Clamped so that far off-screen points (strong zoom) stay within int and QLineF's comfort.
    double operator()(double v) const { return std::clamp(pixel0 + (v - origin) * scale, -kFar, kFar); }
    // The key at a pixel position (the inverse).
    double keyAt(double pixel) const { return origin + (pixel - pixel0) / scale; }
    int column(double pixel) const { return floorOf(pixel); }
    // floor() of a clamped pixel position without libm's floor(), which is a function call on
    // baseline x86-64 (no SSE4.1) and was a third of the time spent per sample.
    static int floorOf(double pixel) { return int(pixel + kFar) - int(kFar); }
    static constexpr double kFar = 1e7;
};

using Iterator = QCPGraphDataContainer::const_iterator;

// Walks a graph's samples forward and interpolates it linearly at increasing keys.
class Interpolator {
public:
    // Starts at the sample at or just before `fromKey` (a binary search, not a walk from the start).
    Interpolator(const QCPGraphDataContainer &data, double fromKey) : m_it(data.findBegin(fromKey)), m_end(data.constEnd()) {}
    // NaN outside the data, in gaps and next to invalid samples.
    double at(double key)
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        while (m_it != m_end && std::next(m_it) != m_end && std::next(m_it)->key <= key)
            ++m_it;
        if (m_it == m_end || key < m_it->key)
            return nan;
        if (m_it->key == key)
            return m_it->value;
        const auto next = std::next(m_it);
        if (next == m_end)
            return nan;
        const double f = (key - m_it->key) / (next->key - m_it->key);
        return m_it->value + f * (next->value - m_it->value);  // NaN when either end is
    }

private:
    Iterator m_it, m_end;
};

}  // namespace

ColumnGraph::ColumnGraph(QCPAxis *keyAxis, QCPAxis *valueAxis) : QCPGraph(keyAxis, valueAxis)
{
}

void ColumnGraph::setErrorBand(QCPGraph *other, const QColor &colour)
{
    m_bandOther = other;
    m_bandColour = colour;
}

void ColumnGraph::draw(QCPPainter *painter)
{
    const QCPAxis *x = keyAxis(), *y = valueAxis();
    if (!x || !y || x->range().size() <= 0 || mDataContainer->isEmpty())
        return;
    if (lineStyle() != lsLine || !scatterStyle().isNone() || x->scaleType() != QCPAxis::stLinear
        || y->scaleType() != QCPAxis::stLinear || x->orientation() != Qt::Horizontal) {
        QCPGraph::draw(painter);  // what this class does not specialise
        return;
    }
    if (m_bandOther && m_bandOther->keyAxis() == x)
        drawBand(painter);
    drawLine(painter);
}

void ColumnGraph::drawLine(QCPPainter *painter) const
{
    const LinearMap px(keyAxis()), py(valueAxis());
    const QCPRange range = keyAxis()->range();
    // Line width in whole pixels (no antialiasing): spans are widened and lengthened by it.
    const int w = std::max(1, int(std::lround(pen().widthF())));
    const int half = (w - 1) / 2;

    QVector<QRect> spans;
    QVector<QLineF> joins;
    spans.reserve(int(keyAxis()->axisRect()->width()) + 2);
    bool havePrevious = false;  // the sample before this column was valid
    int previousColumn = 0;
    double previousX = 0, previousY = 0;
    // findBegin/findEnd include one sample beyond each edge, so lines run off the plot's sides.
    const Iterator end = mDataContainer->findEnd(range.upper);
    Iterator it = mDataContainer->findBegin(range.lower);
    while (it != end) {
        if (std::isnan(it->value)) {
            havePrevious = false;
            ++it;
            continue;
        }
        // One pixel column: the samples before the key of its right edge (the inner loop works
        // on keys and values only: this is where 10,000 samples per curve go).
        const double sx = px(it->key);
        const int column = px.column(sx);
        const double edge = px.keyAt(column + 1);
        const double first = it->value;
        double lo = first, hi = first, last = first;
        for (++it; it != end && it->key < edge; ++it) {
            const double v = it->value;
            if (std::isnan(v))
                break;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            last = v;
        }
        double top = py(hi), bottom = py(lo);
        if (top > bottom)
            std::swap(top, bottom);
        if (havePrevious && column == previousColumn + 1) {
            top = std::min(top, previousY);  // the join to the column before
            bottom = std::max(bottom, previousY);
        } else if (havePrevious) {
            joins.push_back(QLineF(previousX, previousY, sx, py(first)));  // zoomed in: a real segment
        }
        const int t = LinearMap::floorOf(top), b = LinearMap::floorOf(bottom);
        spans.push_back(QRect(column - half, t - half, w, b - t + w));
        havePrevious = true;
        previousColumn = column;
        previousX = sx;
        previousY = py(last);
    }

    applyDefaultAntialiasingHint(painter);
    painter->setPen(Qt::NoPen);
    painter->setBrush(pen().color());
    painter->drawRects(spans.constData(), int(spans.size()));
    if (!joins.isEmpty()) {
        painter->setPen(pen());
        painter->setBrush(Qt::NoBrush);
        painter->drawLines(joins.constData(), int(joins.size()));
    }
}

void ColumnGraph::drawBand(QCPPainter *painter) const
{
    const LinearMap px(keyAxis()), py(valueAxis());
    const QRect area = keyAxis()->axisRect()->rect();
    const int first = area.left(), columns = area.width();
    if (columns <= 0)
        return;
    // Per column, in value space (converted to pixels once per column at the end).
    std::vector<double> lo(size_t(columns), std::numeric_limits<double>::infinity());
    std::vector<double> hi(size_t(columns), -std::numeric_limits<double>::infinity());
    const QCPRange range = keyAxis()->range();
    const QCPGraphDataContainer &other = *m_bandOther->data();
    {
        // At this graph's samples, the other curve interpolated.
        Interpolator otherAt(other, range.lower);
        const Iterator end = mDataContainer->findEnd(range.upper, false);
        Iterator it = mDataContainer->findBegin(range.lower, false);
        while (it != end) {
            const int c = px.column(px(it->key)) - first;
            const double edge = px.keyAt(first + c + 1);
            double l = std::numeric_limits<double>::infinity(), h = -l;
            for (; it != end && it->key < edge; ++it) {
                const double a = it->value, b = otherAt.at(it->key);
                if (std::isnan(a) || std::isnan(b))
                    continue;
                l = std::min(l, std::min(a, b));
                h = std::max(h, std::max(a, b));
            }
            if (c >= 0 && c < columns) {
                lo[size_t(c)] = std::min(lo[size_t(c)], l);
                hi[size_t(c)] = std::max(hi[size_t(c)], h);
            }
        }
    }
    {
        // At each column's centre, both interpolated: the band between samples when zoomed in.
        Interpolator mine(*mDataContainer, range.lower), theirs(other, range.lower);
        for (int c = 0; c < columns; ++c) {
            const double key = px.keyAt(first + c + 0.5);
            const double a = mine.at(key), b = theirs.at(key);
            if (std::isnan(a) || std::isnan(b))
                continue;
            lo[size_t(c)] = std::min({lo[size_t(c)], a, b});
            hi[size_t(c)] = std::max({hi[size_t(c)], a, b});
        }
    }
    QVector<QRect> spans;
    spans.reserve(columns);
    for (int c = 0; c < columns; ++c)
        if (lo[size_t(c)] <= hi[size_t(c)]) {
            int top = LinearMap::floorOf(py(hi[size_t(c)])), bottom = LinearMap::floorOf(py(lo[size_t(c)]));
            if (top > bottom)
                std::swap(top, bottom);
            spans.push_back(QRect(first + c, top, 1, bottom - top + 1));
        }
    applyFillAntialiasingHint(painter);
    painter->setPen(Qt::NoPen);
    painter->setBrush(m_bandColour);
    painter->drawRects(spans.constData(), int(spans.size()));
}

}  // namespace aubs
