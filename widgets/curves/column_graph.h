#pragma once
// A QCPGraph that draws its line, and optionally the error band against another graph, one pixel
// column at a time: the fastest way QPainter's raster engine knows to put 10,000 samples on a few
// hundred pixels, and exact at pixel resolution.
//
// Why not QCPGraph's own drawing: its adaptive sampling keeps up to four points per column, then
// draws every segment with its own drawLine() call (phFastPolylines) or strokes one long polyline
// with joins (wide pens: about 10x slower still); and its channel fill rasterises a polygon with
// thousands of self-intersecting edges. Measured on 52 plots x 3 curves x 10,000 samples
// (bench_studio): 57 ms CPU per redraw with QCPGraph, see docs/studio.md for this class.
//
// The line: every sample's value lands in its pixel column, and each column is filled from the
// lowest to the highest value of the samples in it, including the last sample of the column
// before (the segment joining them). So the min/max envelope is kept exactly: a single-sample
// spike is as tall on screen as in the data. Samples more than one column apart (zoomed in) are
// joined by real line segments. NaN values are gaps.
//
// The error band (setErrorBand): per column, from the lowest to the highest of the two curves at
// the prediction's samples in that column and at the column's centre (the other curve linearly
// interpolated). That hull can exceed the union of the per-sample error intervals only where the
// two curves' own column spans overlap, and there the lines, drawn in the same column, already
// cover it; so what shows is the same as filling the exact region at pixel resolution.

#include <QColor>
#include <QPointer>
#include <qcustomplot.h>

namespace aubs {

class ColumnGraph : public QCPGraph {
    Q_OBJECT
public:
    ColumnGraph(QCPAxis *keyAxis, QCPAxis *valueAxis);

    // Shades between this graph and `other` (nullptr: no band) in `colour` (with its alpha).
    void setErrorBand(QCPGraph *other, const QColor &colour);
    QCPGraph *errorBandGraph() const { return m_bandOther.data(); }

protected:
    void draw(QCPPainter *painter) override;

private:
    void drawBand(QCPPainter *painter) const;
    void drawLine(QCPPainter *painter) const;

    QPointer<QCPGraph> m_bandOther;
    QColor m_bandColour;
};

}  // namespace aubs
