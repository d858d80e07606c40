#include "widgets/dataset/dataset_model.h"

#include "core/metrics/aggregate.h"
#include "widgets/metrics/metric_format.h"

namespace aubs {

DatasetModel::DatasetModel(QObject *parent) : QAbstractTableModel(parent) {}

void DatasetModel::clear()
{
    beginResetModel();
    m_rows.clear();
    endResetModel();
}

void DatasetModel::append(std::vector<metrics::RecordingMetrics> rows)
{
    if (rows.empty())
        return;
    beginInsertRows({}, int(m_rows.size()), int(m_rows.size() + rows.size()) - 1);
    for (metrics::RecordingMetrics &r : rows)
        m_rows.push_back(std::move(r));
    endInsertRows();
}

int DatasetModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int DatasetModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant DatasetModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const metrics::RecordingMetrics &m = m_rows[size_t(index.row())];
    if (role == Qt::ToolTipRole)
        return QStringLiteral("%1\n%2\n%3").arg(m.key.text, m.groundTruthPath, m.predictionPath);
    const int c = index.column();
    if (role == Qt::TextAlignmentRole)
        return c >= Frames ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant();
    if (role != Qt::DisplayRole && role != kSortRole)
        return {};
    switch (c) {
    case Participant: return m.key.participant.isEmpty() ? m.key.text : m.key.participant;
    case Volume: return m.key.volume;
    case Script: return m.key.script;
    case Prediction: return m.predictionSet;
    case Frames: return m.frames;
    default: break;
    }
    return metricCell(metrics::metricValue(m.overall, metrics::kRecordingMetrics[size_t(c - Rmse)]), role);
}

QVariant DatasetModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Participant: return tr("Participant");
    case Volume: return tr("Volume");
    case Script: return tr("Script");
    case Prediction: return tr("Prediction");
    case Frames: return tr("Frames");
    default: return section >= Rmse && section < ColumnCount ? metricHeader(metrics::kRecordingMetrics[size_t(section - Rmse)]) : QVariant();
    }
}

}  // namespace aubs
