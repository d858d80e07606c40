#pragma once
// The largest project file read (loadProject and recovery files): a project holds paths,
// settings and annotations, a few kB to a few MB; a larger file is refused before it is read.

#include <QtGlobal>

namespace aubs {

inline constexpr qint64 kMaxProjectBytes = qint64(256) << 20;

}  // namespace aubs
