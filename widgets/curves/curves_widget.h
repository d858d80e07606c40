#pragma once
// Per-channel plots of every track that has the channel (ground truth against predictions), as
// small multiples: one QCustomPlot holding one QCPAxisRect per shown channel, so 52 plots redraw in
// one pass (one QCustomPlot per channel would cost 52 widget repaints; one rect with 156 graphs is
// 4-5x slower than 52 rects of 3, see docs/studio.md).
//
// - The time cursor is one line per rect on a buffered layer of its own: moving it repaints that
//   layer only, never the curves.
// - Time axes are linked: dragging or wheel-zooming one plot moves them all (horizontal only; the
//   value axes keep their natural ranges: 0-1 for blend shapes, 0-5 for AU intensities).
// - A click (press and release without moving) seeks the clock; double-click fits the whole span.
// - Channels dropped onto a plot are overlaid on it; a channel of another scale (an AU on a blend
//   shape) gets the right-hand axis.
// - Error shading fills between ground truth and each prediction.
// - Curves are ColumnGraphs: drawn per pixel column, min/max envelope kept (column_graph.h).
// - A/B cursors (Shift+click sets A, Ctrl+click B, or the context menu): two dashed lines with a
//   readout of Δt, every curve's value at both and the span's metrics (span_readout.h).
// - A difference curve per shape on request: each prediction minus the ground truth on the
//   ground truth's clock (the prediction interpolated at its times by core/metrics' alignment).
// Samples marked invalid are drawn as gaps (NaN), never as values.

#include <QHash>
#include <QSet>
#include <QWidget>
#include <optional>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPItemStraightLine;
class QCPLayer;
class QLabel;

namespace aubs {

class ColumnGraph;
class Session;

class CurvesWidget : public QWidget {
    Q_OBJECT
public:
    explicit CurvesWidget(Session &session, QWidget *parent = nullptr);

    QCustomPlot *plot() const { return m_plot; }
    int plotCount() const { return int(m_panels.size()); }
    int graphCount() const;
    bool shadeError() const { return m_shadeError; }
    void setShadeError(bool on);
    // The visible time span (clock seconds), the same on every plot.
    void setTimeRange(double from, double to);
    double visibleFrom() const;
    double visibleTo() const;
    // Adds a channel to the plot showing `onChannel` (on the right-hand axis when scales differ).
    void overlay(const QString &onChannel, const QString &channel);
    // The A/B cursors (clock seconds); the readout shows once both are set.
    void setCursorA(double seconds);
    void setCursorB(double seconds);
    void clearSpanCursors();
    std::optional<double> cursorA() const { return m_cursorA; }
    std::optional<double> cursorB() const { return m_cursorB; }
    QString spanReadout() const;  // the readout's rich text, empty until both cursors are set
    // Draws (or removes) prediction minus ground truth on the plot of channel.
    void showDifference(const QString &channel, bool on);
    bool showsDifference(const QString &channel) const { return m_differences.contains(channel); }

protected:
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    struct Panel {
        QString channel;
        QStringList overlays;
        QCPAxisRect *rect = nullptr;
        QCPItemStraightLine *cursor = nullptr;
        QCPItemStraightLine *cursorA = nullptr, *cursorB = nullptr;
        std::vector<std::pair<int, ColumnGraph *>> graphs;  // track index, graph
    };

    void rebuild();
    void restoreViewSettings();
    void saveViewSettings();
    void addGraphs(Panel &panel, const QString &channel, bool rightAxis);
    void fillGraphData(QCPGraph *graph, int trackIndex, const QString &channel);
    void applyShading();
    void refreshOffsets(int trackIndex);
    void moveCursor(double seconds);
    void addDifferenceGraphs(Panel &panel);
    void updateSpanCursors();
    void syncTimeAxes(const QCPAxisRect *source);
    void updateLegend();
    int panelAt(const QPointF &pos) const;

    Session &m_session;
    QCustomPlot *m_plot;
    QLabel *m_legend;
    QLabel *m_readout;
    std::optional<double> m_cursorA, m_cursorB;
    QSet<QString> m_differences;  // channels that show prediction minus ground truth
    QCPLayer *m_cursorLayer = nullptr;
    std::vector<Panel> m_panels;
    QHash<QString, QStringList> m_overlays;  // channel -> channels overlaid on its plot
    bool m_shadeError = true;
    bool m_syncing = false;
    QPointF m_pressPos;
};

}  // namespace aubs
