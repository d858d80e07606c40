#pragma once
// Options every reader accepts (see format.h for the entry points).

#include <QStringList>

namespace aubs {

struct ReadOptions {
    // > 0: the track's nominal rate, instead of the file's (or the format's default). Files
    // without time information (the paper's CSVs, .npy) also get timestamps i / rate from it;
    // files with timestamps keep them.
    double rateOverrideHz = 0.0;
    // OpenFace: samples whose confidence is below this are marked invalid (as are success = 0
    // samples). OpenFace itself reports success = 0 below its own threshold; 0.5 additionally
    // catches the low-confidence frames it still calls successful.
    double minConfidence = 0.5;
    // Non-empty: read only these channels (canonical names: "AU26_r", "jawOpen"); the other value
    // columns are skipped unparsed and unchecked, and a row is not read past the last column
    // still needed. A batch lag table needs 2 of a capture's 61 columns, so most of each file is
    // never parsed. Listed channels the file lacks are absent from the track: the consumer
    // reports what it looked for. The OpenFace reader also keeps confidence and success, which
    // decide validity. Readers of formats without columns (.npy, JSON) read everything.
    QStringList channels;
};

}  // namespace aubs
