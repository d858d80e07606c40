#include "widgets/dataset/label_metrics_model.h"

#include "widgets/metrics/metric_format.h"

#include <map>
#include <tuple>

namespace aubs {

LabelMetricsModel::LabelMetricsModel(QObject *parent) : QAbstractTableModel(parent) {}

void LabelMetricsModel::setLabels(const std::vector<LabelMetrics> &labels)
{
    std::map<std::tuple<QString, QString, QString>, std::vector<const metrics::RecordingMetrics *>> groups;
    for (const LabelMetrics &l : labels)
        groups[{l.metrics.predictionSet, l.tier, l.label}].push_back(&l.metrics);
    beginResetModel();
    m_rows.clear();
    metrics::BootstrapOptions noInterval;
    noInterval.resamples = 0;
    for (const auto &[id, rows] : groups)
        m_rows.push_back({std::get<0>(id), std::get<1>(id), std::get<2>(id), metrics::summarise(rows, noInterval)});
    endResetModel();
}

int LabelMetricsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int LabelMetricsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant LabelMetricsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const Row &r = m_rows[size_t(index.row())];
    const int c = index.column();
    if (role == Qt::TextAlignmentRole)
        return c >= Recordings ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant();
    if (role != Qt::DisplayRole && role != kSortRole)
        return {};
    switch (c) {
    case Prediction: return r.prediction;
    case Tier: return r.tier;
    case Label: return r.label;
    case Recordings: return r.summary.recordings;
    case Frames: return r.summary.frames;
    default: break;
    }
    return metricCell(metrics::metricValue(r.summary.mean, metrics::kRecordingMetrics[size_t(c - Rmse)]), role);
}

QVariant LabelMetricsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Prediction: return tr("Prediction");
    case Tier: return tr("Tier");
    case Label: return tr("Label");
    case Recordings: return tr("Recordings");
    case Frames: return tr("Frames");
    default: return section >= Rmse && section < ColumnCount ? metricHeader(metrics::kRecordingMetrics[size_t(section - Rmse)]) : QVariant();
    }
}

}  // namespace aubs
