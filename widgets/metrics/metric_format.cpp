#include "widgets/metrics/metric_format.h"

#include <QCoreApplication>
#include <cmath>
#include <limits>

namespace aubs {

QString metricText(double value)
{
    return std::isnan(value) ? QStringLiteral("–") : QString::number(value, 'f', 4);
}

QVariant metricCell(double value, int role)
{
    switch (role) {
    case Qt::DisplayRole: return metricText(value);
    case kSortRole: return std::isnan(value) ? std::numeric_limits<double>::infinity() : value;
    case Qt::TextAlignmentRole: return int(Qt::AlignRight | Qt::AlignVCenter);
    default: return {};
    }
}

QString metricHeader(metrics::Metric metric)
{
    switch (metric) {
    case metrics::Metric::Rmse: return QCoreApplication::translate("aubs::MetricHeader", "RMSE");
    case metrics::Metric::Mae: return QCoreApplication::translate("aubs::MetricHeader", "MAE");
    case metrics::Metric::R2: return QCoreApplication::translate("aubs::MetricHeader", "R²");
    case metrics::Metric::Cosine: return QCoreApplication::translate("aubs::MetricHeader", "Cosine");
    case metrics::Metric::Precision: return QCoreApplication::translate("aubs::MetricHeader", "Precision");
    case metrics::Metric::Recall: return QCoreApplication::translate("aubs::MetricHeader", "Recall");
    }
    return {};
}

}  // namespace aubs
