#include "widgets/metrics/shape_metrics_model.h"

#include "widgets/metrics/metric_format.h"

namespace aubs {

ShapeMetricsModel::ShapeMetricsModel(QObject *parent) : QAbstractTableModel(parent) {}

void ShapeMetricsModel::setResults(const std::vector<metrics::RecordingMetrics> &results)
{
    beginResetModel();
    m_results = results;
    m_rows.clear();
    for (const metrics::RecordingMetrics &m : m_results)
        for (const metrics::ChannelScores &c : m.channels)
            m_rows.push_back({m.predictionSet, &c});
    endResetModel();
}

int ShapeMetricsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int ShapeMetricsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ShapeMetricsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const Row &r = m_rows[size_t(index.row())];
    const metrics::Scores &s = r.scores->scores;
    if (index.column() == Shape || index.column() == Prediction) {
        if (role != Qt::DisplayRole && role != kSortRole)
            return {};
        return index.column() == Shape ? r.scores->name : r.prediction;
    }
    const double v = index.column() == R2        ? s.r2
                     : index.column() == Rmse    ? s.rmse
                     : index.column() == Mae     ? s.mae
                     : index.column() == Pearson ? s.pearson
                     : index.column() == Precision ? s.precision
                                                   : s.recall;
    return metricCell(v, role);
}

QVariant ShapeMetricsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Shape: return tr("Blend shape");
    case Prediction: return tr("Prediction");
    case R2: return metricHeader(metrics::Metric::R2);
    case Rmse: return metricHeader(metrics::Metric::Rmse);
    case Mae: return metricHeader(metrics::Metric::Mae);
    case Pearson: return tr("Pearson r");
    case Precision: return metricHeader(metrics::Metric::Precision);
    case Recall: return metricHeader(metrics::Metric::Recall);
    default: return {};
    }
}

}  // namespace aubs
