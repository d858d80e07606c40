#pragma once
// The audio panel, under the curves: the waveform of the recording's audio (the audio stream of
// its video) on the clock, zoomed and scrolled with the curves (it follows the curves' time
// range), with mute and volume for playback. The peak cache is built once in the background;
// until then, and when there is no audio, the panel says why it is silent.

#include "core/audio/peak_cache.h"

#include <QFutureWatcher>
#include <QWidget>
#include <atomic>
#include <memory>

class QCheckBox;
class QLabel;
class QSlider;

namespace aubs {

class Session;
class WaveformView;
class AudioPlayer;

class AudioPanel : public QWidget {
    Q_OBJECT
public:
    explicit AudioPanel(Session &session, QWidget *parent = nullptr);
    ~AudioPanel() override;

    // The track whose audio is shown (-1: none), and whether its peak cache is ready.
    int audioTrack() const { return m_track; }
    bool isReady() const;
    WaveformView *view() const { return m_view; }
    AudioPlayer *player() const { return m_player.get(); }

private:
    struct Built {
        std::shared_ptr<const audio::PeakCache> cache;
        QString error;
    };
    void chooseTrack();
    void followCurves();
    void updateStatus();
    double clockOffset() const;
    void cancelBuild();

    Session &m_session;
    WaveformView *m_view;
    QCheckBox *m_mute;
    QSlider *m_volume;
    QLabel *m_status;
    std::unique_ptr<AudioPlayer> m_player;
    int m_track = -1;
    QString m_path;
    int m_stream = -1;
    double m_streamOffset = 0.0;  // the stream's start against the video's first frame
    QString m_error;
    QFutureWatcher<Built> m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancel;
};

}  // namespace aubs
