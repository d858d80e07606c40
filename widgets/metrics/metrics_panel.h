#pragma once
// The metrics panel: the paper's metrics of the current recording (every prediction track against
// the ground truth) as summary numbers (frames, RMSE, MAE, R², cosine, activation precision and
// recall per prediction) and a sortable per-blend-shape table (R², RMSE, MAE, Pearson r,
// precision, recall). Selecting a row shows that shape's curves (Session::setShownChannels).
// Mode paper (frames by index, as the paper) or time (on the clock, offsets applied), optionally
// only inside (or outside) the annotations of a tier or one of its labels.
//
// Recomputed on a worker thread (QtConcurrent) whenever tracks, offsets or annotations change,
// debounced so that dragging an offset does not queue a computation per mouse move; a change
// while one runs starts one more when it ends, and only the newest result is shown.

#include "widgets/metrics/recording_evaluation.h"

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QSortFilterProxyModel;
class QTableView;
class QTableWidget;

namespace aubs {

class ShapeMetricsModel;

class MetricsPanel : public QWidget {
    Q_OBJECT
public:
    explicit MetricsPanel(Session &session, QWidget *parent = nullptr);
    ~MetricsPanel() override;

    QComboBox *modeBox() const { return m_mode; }
    QComboBox *restrictionBox() const { return m_restriction; }
    QComboBox *insideBox() const { return m_inside; }
    QTableWidget *summaryTable() const { return m_summary; }
    QTableView *shapeView() const { return m_shapes; }
    ShapeMetricsModel *shapeModel() const { return m_model; }
    QSortFilterProxyModel *shapeProxy() const { return m_proxy; }
    const RecordingEvaluation &evaluation() const { return m_evaluation; }
    QString message() const;
    bool isComputing() const { return m_watcher.isRunning() || m_debounce.isActive(); }

    metrics::MetricOptions options() const;
    AnnotationRestriction restriction() const;

signals:
    void updated();  // a new evaluation (or a reason why there is none) is shown

private:
    void scheduleUpdate();
    void recompute();
    void showEvaluation(const RecordingEvaluation &evaluation);
    void restoreViewSettings();
    // Keeps the choice `wanted` ({tier, label}) when it still exists.
    void rebuildRestrictionChoices(const QStringList &wanted);
    void showSelectedShape();
    void saveViewSettings();

    Session &m_session;
    QComboBox *m_mode;
    QComboBox *m_restriction;
    QComboBox *m_inside;
    QTableWidget *m_summary;
    QTableView *m_shapes;
    ShapeMetricsModel *m_model;
    QSortFilterProxyModel *m_proxy;
    QLabel *m_message;
    QTimer m_debounce;
    QFutureWatcher<RecordingEvaluation> m_watcher;
    bool m_pending = false;
    RecordingEvaluation m_evaluation;
};

}  // namespace aubs
