#pragma once
// Plays one audio stream through Qt Multimedia's QAudioSink, slaved to the session's one clock:
// the clock keeps the time (video and curves follow it), the sound follows the clock.
//
//   - play/pause/loop: the clock's playingChanged starts and stops the sink; a loop or a seek
//     during playback is a jump of the clock, and the player repositions the decoder there;
//   - drift: on every tick the time being heard (the sound server's playback time of the stream,
//     QAudioSink::processedUSecs) is compared with the clock; beyond kResyncSeconds samples are
//     skipped or silence inserted without stopping the sink; beyond kRestartSeconds (a seek or
//     a loop) the sink restarts there;
//   - speed: 0.5x to 2x plays through SoundTouch's time stretcher (tempo changed, pitch kept);
//     outside that range the sound is muted (the clock still plays);
//   - scrubbing: a seek while paused plays a short snippet (kSnippetSeconds) from there, as ELAN
//     does;
//   - mute and volume per player (one per audio track).
//
// Decoding runs in the sink's pull callbacks on the GUI thread, a few blocks of 10-20 ms at a
// time (PCM and AAC decode at hundreds of times real time).

#include <QObject>
#include <QString>
#include <memory>

class QAudioSink;

namespace aubs {

class Clock;
class AudioFeed;

class AudioPlayer : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.5;
    static constexpr double kMaxSpeed = 2.0;
    static constexpr double kResyncSeconds = 0.010;   // drift corrected in place beyond this
    static constexpr double kRestartSeconds = 0.250;  // a jump: the sink restarts
    static constexpr double kSnippetSeconds = 0.12;

    explicit AudioPlayer(Clock &clock, QObject *parent = nullptr);
    ~AudioPlayer() override;

    // Opens the stream (throws FileError); clockOffset is the clock time of its sample 0.
    void open(const QString &path, int streamIndex, double clockOffset);
    void close();
    bool isOpen() const;
    void setClockOffset(double seconds);
    double clockOffset() const { return m_offset; }

    void setMuted(bool muted);
    bool isMuted() const { return m_muted; }
    void setVolume(double linear);  // 0..1
    double volume() const { return m_volume; }
    // Why there is no sound now ("muted", "speed outside 0.5x-2x", "no audio device", ...); empty
    // while sound plays or may play.
    QString silenceReason() const;

    // The clock time whose sound the device is playing now (estimate), NaN when not playing.
    double heardTime() const;
    int resyncCount() const { return m_resyncs; }

signals:
    void stateChanged();

private:
    void onPlayingChanged(bool playing);
    void onTimeChanged(double seconds);
    void onSpeedChanged(double speed);
    void startAt(double clockTime, double stopAfter);
    void stop();
    void applyVolume();

    Clock &m_clock;
    std::unique_ptr<AudioFeed> m_feed;
    std::unique_ptr<QAudioSink> m_sink;
    double m_offset = 0.0;
    bool m_muted = false;
    double m_volume = 1.0;
    int m_resyncs = 0;
    qint64 m_startFrame = 0;  // stream sample the sink started from
    double m_tempo = 1.0;
    qint64 m_adjusted = 0;     // stream samples skipped (> 0) or silence inserted (< 0) since
    qint64 m_settleUntil = 0;  // no drift correction before this processedUSecs
    static constexpr int kBiasTicks = 8;
    double m_bias = 0.0;       // heard minus clock at the start (the server's hidden latency)
    int m_biasTicks = 0;
    bool m_playing = false;
    QString m_deviceError;
};

}  // namespace aubs
