#pragma once
// The per-blend-shape metrics of one recording as a table: one row per (prediction, shape) with
// R², RMSE, MAE, Pearson r and activation precision/recall (core/metrics' ChannelScores). Sorting
// goes through a QSortFilterProxyModel on kSortRole (metric_format.h).

#include "core/metrics/recording_metrics.h"

#include <QAbstractTableModel>

namespace aubs {

class ShapeMetricsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Shape, Prediction, R2, Rmse, Mae, Pearson, Precision, Recall, ColumnCount };

    explicit ShapeMetricsModel(QObject *parent = nullptr);

    void setResults(const std::vector<metrics::RecordingMetrics> &results);
    const metrics::ChannelScores &row(int r) const { return *m_rows.at(size_t(r)).scores; }
    QString predictionOf(int r) const { return m_rows.at(size_t(r)).prediction; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    struct Row {
        QString prediction;
        const metrics::ChannelScores *scores;  // into m_results
    };
    std::vector<metrics::RecordingMetrics> m_results;
    std::vector<Row> m_rows;
};

}  // namespace aubs
