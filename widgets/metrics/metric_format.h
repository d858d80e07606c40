#pragma once
// How the metric tables (metrics panel, dataset panel) show numbers: four decimals, "–" for an
// undefined value (NaN), right-aligned, a sort key that puts undefined values after every number
// in ascending order, and the translated column titles of the recording-level metrics.

#include "core/metrics/aggregate.h"

#include <QVariant>

namespace aubs {

// Qt::UserRole of the metric tables: the value to sort by (a double, or a string for text columns).
constexpr int kSortRole = Qt::UserRole;

QString metricText(double value);
// The cell of a metric value for a role: text, sort key or alignment; {} for other roles.
QVariant metricCell(double value, int role);
// "RMSE", "MAE", "R²", "Cosine", "Precision", "Recall", translated.
QString metricHeader(metrics::Metric metric);

}  // namespace aubs
