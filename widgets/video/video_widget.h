#pragma once
// The video panel: shows the frame of the video track for the clock time minus the video's offset
// (ELAN-style media synchronisation), decoded on a VideoWorker thread. Before the video starts or
// after it ends, the panel says so instead of freezing on a frame.

#include <QImage>
#include <QWidget>
#include <memory>

namespace aubs {

class Session;
class VideoWorker;

class VideoWidget : public QWidget {
    Q_OBJECT
public:
    explicit VideoWidget(Session &session, QWidget *parent = nullptr);
    ~VideoWidget() override;

    // The track shown: the selected track when it is a video, else the first video (-1: none).
    int videoTrack() const { return m_track; }
    // Index of the frame on screen (-1: none) and of the frame the clock asks for.
    int shownFrame() const { return m_shownIndex; }
    int wantedFrame() const;
    // True when the frame on screen is the one the clock asks for (or there is nothing to show).
    bool isSettled() const;
    const QImage &image() const { return m_image; }
    // The decoding thread (nullptr: no video), e.g. for its cache statistics.
    const VideoWorker *worker() const { return m_worker.get(); }

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void chooseTrack();
    void requestFrame();
    double videoTime() const;

    Session &m_session;
    int m_track = -1;
    QString m_path;
    std::unique_ptr<VideoWorker> m_worker;
    QImage m_image;
    int m_shownIndex = -1;
    double m_shownTimestamp = 0.0;
    bool m_shownIsExact = true;  // false: a stand-in while the exact frame is decoded
    QString m_error;
    bool m_wasOutside = true;
};

}  // namespace aubs
