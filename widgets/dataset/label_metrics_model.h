#pragma once
// Per-label results of a data set (issue 8): for each prediction set, tier and label, the paper's
// mean (each recording once) of the metrics scored only inside that label's intervals, with the
// number of recordings and frames it covers.

#include "core/metrics/aggregate.h"
#include "widgets/dataset/dataset_job.h"

#include <QAbstractTableModel>

namespace aubs {

class LabelMetricsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Prediction, Tier, Label, Recordings, Frames, Rmse, Mae, R2, Cosine, Precision, Recall, ColumnCount };

    explicit LabelMetricsModel(QObject *parent = nullptr);

    // Regroups every label result seen so far.
    void setLabels(const std::vector<LabelMetrics> &labels);

    struct Row {
        QString prediction, tier, label;
        metrics::Summary summary;
    };
    const Row &row(int r) const { return m_rows.at(size_t(r)); }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    std::vector<Row> m_rows;
};

}  // namespace aubs
