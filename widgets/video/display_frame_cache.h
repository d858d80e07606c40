#pragma once
// Decoded frames at the size the video panel paints them, kept around the cursor so that scrubbing
// and playback within the cached span show the exact frame without decoding (as an editor's proxy
// clips, e.g. Kdenlive's, but in memory and at display size).
//
// Held as JPEG at quality 92 (libjpeg-turbo through OpenCV: about 5 ms to compress and 3 ms to
// expand an 800x450 frame here): 15-20 times smaller than raw BGR, so a 256 MB budget holds
// minutes of a 1080p video shown at 800x450 instead of 8 s. The frame is the exact one (found by
// its decoded timestamp); its pixels differ from the decoder's by JPEG q92 at display size, which
// does not show. Raw frames would fill the budget before one scrub gesture's range.
//
// Bounded in bytes. The span kept is two thirds ahead of the cursor and one third behind it
// (playback and forward scrubbing read ahead; the frames behind serve scrubbing back). When a
// frame is added beyond the budget, the frame farthest from the cursor goes, frames behind
// counting double. Used by the VideoWorker thread only (not thread-safe).

#include <QHash>
#include <QImage>
#include <QSet>
#include <vector>

namespace aubs {

class DisplayFrameCache {
public:
    struct Frame {
        QImage image;
        int index = -1;          // the decoded frame's number (from its timestamp)
        double timestamp = 0.0;  // the decoded frame's presentation time (seconds)
    };

    explicit DisplayFrameCache(qint64 byteLimit) : m_limit(byteLimit) {}

    // Frames kept at another size are dropped (the panel was resized).
    void setDisplaySize(QSize size);
    QSize displaySize() const { return m_size; }
    void setCursor(int frameIndex) { m_cursor = frameIndex; }

    // The frame, expanded (a null image when not held).
    Frame find(int index) const;
    // The held frame nearest to `index` within maxDistance frames (a null image when none).
    Frame nearest(int index, int maxDistance) const;
    bool contains(int index) const { return m_frames.contains(index); }
    void insert(const Frame &frame);
    // A frame the decoder could not deliver under its own number (past the real end of a stream
    // whose header promised more): never asked for again until the size changes.
    void markUndecodable(int index) { m_undecodable.insert(index); }
    // The next frame to decode in the background (-1: the span around the cursor is complete).
    int nextToFill(int frameCount) const;

    int frameCount() const { return int(m_frames.size()); }
    qint64 bytes() const { return m_bytes; }
    qint64 byteLimit() const { return m_limit; }

private:
    struct Stored {
        std::vector<uchar> jpeg;
        int index = -1;
        double timestamp = 0.0;
    };
    int distance(int index) const { return index >= m_cursor ? index - m_cursor : 2 * (m_cursor - index); }
    // How many frames fit in the budget (at least 2), from the mean size of the frames held.
    int capacity() const;

    qint64 m_limit;
    qint64 m_bytes = 0;
    QSize m_size;
    int m_cursor = 0;
    QHash<int, Stored> m_frames;
    QSet<int> m_undecodable;
};

}  // namespace aubs
