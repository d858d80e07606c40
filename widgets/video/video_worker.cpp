#include "widgets/video/video_worker.h"

#include "core/io/file_error.h"
#include "core/video/frame_decoder.h"
#include "core/video/keyframe_index.h"
#include "widgets/video/display_frame_cache.h"

#include <QElapsedTimer>
#include <QScopeGuard>
#include <QtConcurrent/QtConcurrentRun>
#include <opencv2/imgproc.hpp>
#include <memory>

namespace aubs {

qint64 monotonicNs()
{
    static QElapsedTimer timer = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return timer.nsecsElapsed();
}

namespace {

// Scaled to the size the widget paints (never up: the widget scales up), as a QImage it owns.
QImage displayImage(const cv::Mat &bgr, QSize size)
{
    cv::Mat scaled = bgr;
    if (size.isValid() && (size.width() < bgr.cols || size.height() < bgr.rows)) {
        const double k = std::min(double(size.width()) / bgr.cols, double(size.height()) / bgr.rows);
        cv::resize(bgr, scaled, cv::Size(std::max(1, int(bgr.cols * k)), std::max(1, int(bgr.rows * k))), 0, 0,
                   cv::INTER_LINEAR);
    }
    return QImage(scaled.data, scaled.cols, scaled.rows, int(scaled.step), QImage::Format_BGR888).copy();
}

}  // namespace

VideoWorker::VideoWorker(QString path, qint64 cacheBytes, QObject *parent)
    : QThread(parent), m_path(std::move(path)), m_cacheBytes(cacheBytes)
{
}

VideoWorker::~VideoWorker()
{
    {
        QMutexLocker lock(&m_mutex);
        m_stop = true;
        m_wake.wakeAll();
    }
    wait();
}

void VideoWorker::request(double videoSeconds, QSize targetSize)
{
    QMutexLocker lock(&m_mutex);
    m_seconds = videoSeconds;
    m_size = targetSize;
    m_pending = true;
    m_requestedAt = monotonicNs();
    m_wake.wakeAll();
}

bool VideoWorker::isIdle() const
{
    QMutexLocker lock(&m_mutex);
    return !m_pending && !m_busy;
}

VideoWorker::CacheStats VideoWorker::cacheStats() const
{
    QMutexLocker lock(&m_mutex);
    return m_cacheStats;
}

void VideoWorker::run()
{
    std::unique_ptr<FrameDecoder> decoder;
    try {
        decoder = std::make_unique<FrameDecoder>(m_path);
    } catch (const FileError &e) {
        QMutexLocker lock(&m_mutex);
        m_pending = false;
        emit failed(e.toString());
        return;
    }
    // The keyframe scan reads the file on the other core while this thread shows the first frames.
    auto stopScan = std::make_shared<std::atomic<bool>>(false);
    QFuture<std::vector<int>> keyframes = QtConcurrent::run([path = m_path, stopScan] { return scanKeyframes(path, stopScan.get()); });
    const auto stopScanOnExit = qScopeGuard([&] { stopScan->store(true); });
    // A decode is given up when the newest request does not lie on its way (latest wins, also
    // inside a long decode), and at once when the thread is asked to stop.
    const FrameDecoder::GiveUp giveUp = [&](int target) {
        QMutexLocker lock(&m_mutex);
        return m_stop || (m_pending && !decoder->leadsTo(target, decoder->frameIndexAt(m_seconds)));
    };
    DisplayFrameCache cache(m_cacheBytes);
    CacheStats stats;
    stats.byteLimit = m_cacheBytes;
    const auto decodeIntoCache = [&](int index) -> DisplayFrameCache::Frame {
        const DecodedFrame f = decoder->frame(index, giveUp);
        if (!f.isValid() && giveUp(index))
            return {};  // given up, not undecodable: asked again when wanted
        if (!f.isValid() || f.index != index) {
            cache.markUndecodable(index);
            if (!f.isValid())
                return {};
        }
        DisplayFrameCache::Frame frame{displayImage(f.bgr, cache.displaySize()), f.index, f.timestamp};
        cache.insert(frame);
        return frame;  // the decoder's own pixels: the cached copy is for the next time
    };
    // A preview is worth its JPEG expansion (3 ms) only ahead of a decode of more than a few frames,
    // and only from within a second of the target.
    constexpr int kPreviewAfterFrames = 4;
    const int previewDistance = std::max(1, int(std::lround(decoder->info().fps)));
    int lastIndex = -1;
    bool started = false;  // the cache fills only around a frame that was asked for
    for (;;) {
        if (!decoder->hasKeyframes() && keyframes.isValid() && keyframes.isFinished()) {
            decoder->setKeyframes(keyframes.result());
            keyframes = {};
        }
        double seconds;
        QSize size;
        qint64 requestedAt;
        const int fill = started ? cache.nextToFill(decoder->info().frameCount) : -1;
        {
            QMutexLocker lock(&m_mutex);
            m_busy = false;
            stats.frames = cache.frameCount();
            stats.bytes = cache.bytes();
            stats.complete = started && fill < 0;
            m_cacheStats = stats;
            while (!m_pending && !m_stop && fill < 0)
                m_wake.wait(&m_mutex);
            if (m_stop)
                return;
            if (!m_pending) {
                lock.unlock();
                decodeIntoCache(fill);  // one frame, then look at the requests again
                continue;
            }
            seconds = m_seconds;
            size = m_size;
            requestedAt = m_requestedAt;
            m_pending = false;
            m_busy = true;
        }
        const int index = decoder->frameIndexAt(seconds);
        started = true;
        cache.setCursor(index);
        if (size != cache.displaySize()) {
            cache.setDisplaySize(size);
            lastIndex = -1;
        }
        if (index == lastIndex)
            continue;  // already shown
        DisplayFrameCache::Frame frame = cache.find(index);
        if (!frame.image.isNull()) {
            ++stats.hits;
        } else {
            ++stats.misses;
            // A long decode (a seek into a GOP): meanwhile the nearest frame held, marked as such,
            // if it is nearer than the frame on screen (in playback it rarely is: no use showing
            // the last frame again).
            if (decoder->framesToDecode(index) > kPreviewAfterFrames) {
                const DisplayFrameCache::Frame near = cache.nearest(index, previewDistance);
                if (!near.image.isNull() && (lastIndex < 0 || std::abs(near.index - index) < std::abs(lastIndex - index)))
                    emit frameReady(near.image, near.index, near.timestamp, requestedAt, false);
            }
            frame = decodeIntoCache(index);
        }
        if (frame.image.isNull())
            continue;
        lastIndex = index;
        emit frameReady(frame.image, frame.index, frame.timestamp, requestedAt, true);
    }
}

}  // namespace aubs
