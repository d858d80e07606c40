#pragma once
// The blend-shape readers' shared step: map a file's names (a CSV header, facsNames, .npy's
// implied order) to canonical channels in one canonical order, so that every blend-shape track
// lists its channels the same way (the 52 in Live Link Face order, the paper's model output
// order, then the 9 rotations), whatever order the file used.

#include <QString>
#include <QStringList>
#include <vector>

namespace aubs {

// The 52 blend shapes in Live Link Face order, then the 9 rotations.
const QStringList &canonicalBlendShapeOrder();

struct BlendShapeColumns {
    QStringList channels;              // canonical names present, in canonical order
    std::vector<int> outputOfInput;    // per input name: index in channels, or -1 (not a channel)
    QStringList unmapped;              // input names with no canonical counterpart
    QStringList ignored;               // known non-channels (MediaPipe "_neutral")
    QStringList missingBlendShapes;    // of the 52, those the input lacks
    int blendShapeCount() const { return int(channels.size()) - rotationCount; }
    int rotationCount = 0;
    bool projected = false;            // keepOnly left some mapped channels out
};

// Maps names; empty entries are not channels (columns the caller handles itself). Throws
// FileError naming path (and line, column when line > 0) when two names map to the same
// channel, and when no blend shape maps at all.
BlendShapeColumns mapBlendShapeColumns(const QStringList &names, const QString &path, qint64 line = 0);

// A projected read (ReadOptions::channels): only the channels in keep remain, in canonical order;
// the other inputs map to -1. An empty keep keeps everything.
BlendShapeColumns keepOnly(BlendShapeColumns columns, const QStringList &keep);

// Notes for SourceInfo: how many mapped, which were unmapped, ignored or missing.
QStringList mappingNotes(const BlendShapeColumns &columns);

}  // namespace aubs
