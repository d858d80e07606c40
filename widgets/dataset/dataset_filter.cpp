#include "widgets/dataset/dataset_filter.h"

#include "widgets/dataset/dataset_model.h"
#include "widgets/metrics/metric_format.h"

namespace aubs {

DatasetFilter::DatasetFilter(QObject *parent) : QSortFilterProxyModel(parent)
{
    setSortRole(kSortRole);
    // Rows arrive in batches while sorted: keep the order live instead of re-sorting by hand.
    setDynamicSortFilter(true);
}

void DatasetFilter::set(QString &field, const QString &value)
{
    if (field == value)
        return;
    field = value;
    invalidateRowsFilter();
}

void DatasetFilter::setText(const QString &text)
{
    set(m_text, text.trimmed());
}

void DatasetFilter::setParticipant(const QString &value)
{
    set(m_participant, value);
}

void DatasetFilter::setVolume(const QString &value)
{
    set(m_volume, value);
}

void DatasetFilter::setScript(const QString &value)
{
    set(m_script, value);
}

bool DatasetFilter::filterAcceptsRow(int sourceRow, const QModelIndex &) const
{
    const auto *model = static_cast<const DatasetModel *>(sourceModel());
    const metrics::RecordingMetrics &m = model->row(sourceRow);
    if ((!m_participant.isEmpty() && m.key.participant != m_participant) || (!m_volume.isEmpty() && m.key.volume != m_volume)
        || (!m_script.isEmpty() && m.key.script != m_script))
        return false;
    return m_text.isEmpty() || m.key.text.contains(m_text, Qt::CaseInsensitive)
           || m.predictionSet.contains(m_text, Qt::CaseInsensitive);
}

}  // namespace aubs
