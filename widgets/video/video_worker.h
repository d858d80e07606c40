#pragma once
// Decodes a video on its own thread so scrubbing never blocks the window. Requests are "latest
// wins": while a frame is being decoded, newer requests replace older ones, so a fast scrub
// decodes only the frames it can show and the display catches up as soon as the mouse stops.
// Frames are scaled to the requested size and converted to QImage on the worker, not the GUI thread.
//
// Between requests the same thread fills a DisplayFrameCache around the last requested frame,
// reading forward without seeking (the cheapest way through a long-GOP H.264 stream), one frame at
// a time so that a request never waits for more than one frame of filling. A requested frame in the
// cache is shown at once; it is the exact frame (found by its decoded timestamp like any other),
// only already scaled. One thread and one decoder: a second one would compete for the same two
// cores and seek the same stream twice.
//
// A request the decoder can only reach by a long decode (a seek into a long GOP) is answered twice:
// first with the nearest cached frame, marked not exact, then with the exact frame. A decode under
// way is given up as soon as a newer request does not lie on its way (FrameDecoder::GiveUp).

#include <QImage>
#include <QMutex>
#include <QSize>
#include <QThread>
#include <QWaitCondition>
#include <atomic>

namespace aubs {

class VideoWorker : public QThread {
    Q_OBJECT
public:
    // 256 MB of JPEG-compressed display-size frames (display_frame_cache.h).
    static constexpr qint64 kDefaultCacheBytes = 256ll << 20;

    explicit VideoWorker(QString path, qint64 cacheBytes = kDefaultCacheBytes, QObject *parent = nullptr);
    ~VideoWorker() override;  // stops and joins the thread

    // Thread-safe. videoSeconds is time on the video's own clock (clock time minus its offset).
    void request(double videoSeconds, QSize targetSize);
    // True when no request is pending or being decoded (filling the cache does not count).
    bool isIdle() const;

    struct CacheStats {
        int frames = 0;
        qint64 bytes = 0;
        qint64 byteLimit = 0;
        int hits = 0;    // requests answered from the cache
        int misses = 0;  // requests that had to be decoded
        bool complete = false;  // the span around the cursor is filled
    };
    CacheStats cacheStats() const;

signals:
    // requestedAtNs: QElapsedTimer-style monotonic time of the request this frame answers.
    // exact: false for a stand-in (the nearest cached frame) while the requested frame is decoded.
    void frameReady(const QImage &image, int index, double timestamp, qint64 requestedAtNs, bool exact);
    void failed(const QString &message);

protected:
    void run() override;

private:
    const QString m_path;
    mutable QMutex m_mutex;
    QWaitCondition m_wake;
    bool m_pending = false;
    bool m_busy = false;
    bool m_stop = false;
    double m_seconds = 0.0;
    QSize m_size;
    qint64 m_requestedAt = 0;
    const qint64 m_cacheBytes;
    CacheStats m_cacheStats;  // published by the worker under m_mutex
};

// Monotonic nanoseconds (the clock of frameReady's requestedAtNs).
qint64 monotonicNs();

}  // namespace aubs
