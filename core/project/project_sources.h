#pragma once
// The files a project was read from: what no save or export of the studio may replace
// (saveProject refuses them; core/io/atomic_write.h, refuseOutputOntoInputs).

#include "core/project/project.h"

#include <QStringList>

namespace aubs {

// The files the project's tracks and videos were read from.
QStringList projectSourceFiles(const Project &project);

}  // namespace aubs
