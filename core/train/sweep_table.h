#pragma once
// The results of a sweep (`aubs train --sweep`, one .aubsmodel per configuration) in the layout
// of the paper's Table 1: network, scheduler, batch size, hidden size, patience, then the test
// means R2, RMSE, activation precision and recall. What `aubs merge MODEL.aubsmodel...` prints.

#include <QString>
#include <QStringList>

namespace aubs::train {

// Throws FileError naming a manifest that is not JSON or holds no "training" record.
QString sweepTableText(const QStringList &manifests);

}  // namespace aubs::train
