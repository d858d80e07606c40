#pragma once
// The recordings of a data set as a table: one row per recording and prediction set with the
// recording's participant, volume and script (from its key), frames and the paper's metrics.
// Rows are appended as the background job delivers them (beginInsertRows, so views and the
// filter proxy update incrementally). Sort by kSortRole (widgets/metrics/metric_format.h).

#include "core/metrics/recording_metrics.h"

#include <QAbstractTableModel>

namespace aubs {

class DatasetModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Participant, Volume, Script, Prediction, Frames, Rmse, Mae, R2, Cosine, Precision, Recall, ColumnCount };

    explicit DatasetModel(QObject *parent = nullptr);

    void clear();
    void append(std::vector<metrics::RecordingMetrics> rows);
    const metrics::RecordingMetrics &row(int r) const { return m_rows.at(size_t(r)); }
    const std::vector<metrics::RecordingMetrics> &rows() const { return m_rows; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    std::vector<metrics::RecordingMetrics> m_rows;
};

}  // namespace aubs
