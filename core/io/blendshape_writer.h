#pragma once
// Writers of blend-shape tracks (see docs/io.md, "Writers"). Both write atomically (writeFileAtomically:
// the old file stays until the new one is complete) and print floats in their shortest form
// that reads back to the same float, so a write-read round trip is exact.

#include "core/model/track.h"

#include <QString>
#include <QStringList>

namespace aubs {

// Live Link Face layout: Timecode,BlendShapeCount and the 61 channels (52 blend shapes in Live
// Link order, PascalCase, then 9 rotations). Timecodes come from the timestamps at the track's
// nominal rate rounded to whole frames per second (at least 1), starting at 00:00:00:00;
// invalid samples are written as "timecode,0" rows (Live Link Face's "tracking lost").
// Channels the track lacks are written as 0 (rotations absent from a capture are 0 in Live
// Link Face's own files) and listed in the returned warnings. Throws FileError when the file
// cannot be written, when the track has no blend shape, or when its rate is not positive.
QStringList writeLiveLinkFaceCsv(const Track &track, const QString &path);

// The paper's layout: the 52 blend shapes in Live Link order, PascalCase, no time column.
// Missing channels are written as 0, NaN as an empty cell; both are listed in the warnings
// (the layout cannot mark invalid samples).
QStringList writePaperCsv(const Track &track, const QString &path);

}  // namespace aubs
