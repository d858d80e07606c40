#include "widgets/audio/audio_player.h"

#include "widgets/audio/audio_feed.h"
#include "widgets/session/clock.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QMediaDevices>
#include <cmath>

namespace aubs {

namespace {
// The sink's buffer: short enough for a scrub to answer at once, long enough not to underrun on
// a loaded 2-core machine.
constexpr double kBufferSeconds = 0.060;
}  // namespace

AudioPlayer::AudioPlayer(Clock &clock, QObject *parent) : QObject(parent), m_clock(clock)
{
    connect(&m_clock, &Clock::playingChanged, this, &AudioPlayer::onPlayingChanged);
    connect(&m_clock, &Clock::timeChanged, this, &AudioPlayer::onTimeChanged);
    connect(&m_clock, &Clock::speedChanged, this, &AudioPlayer::onSpeedChanged);
}

AudioPlayer::~AudioPlayer()
{
    stop();
}

void AudioPlayer::open(const QString &path, int streamIndex, double clockOffset)
{
    close();
    m_feed = std::make_unique<AudioFeed>(path, streamIndex);
    m_offset = clockOffset;
    if (QMediaDevices::defaultAudioOutput().isNull())
        m_deviceError = tr("no audio output device");
    else
        m_deviceError.clear();
    if (m_clock.isPlaying())
        onPlayingChanged(true);
    emit stateChanged();
}

void AudioPlayer::close()
{
    stop();
    m_feed.reset();
    emit stateChanged();
}

bool AudioPlayer::isOpen() const
{
    return m_feed != nullptr;
}

void AudioPlayer::setClockOffset(double seconds)
{
    m_offset = seconds;
    if (m_playing)
        startAt(m_clock.time(), 0.0);
}

void AudioPlayer::setMuted(bool muted)
{
    m_muted = muted;
    applyVolume();
    emit stateChanged();
}

void AudioPlayer::setVolume(double linear)
{
    m_volume = std::clamp(linear, 0.0, 1.0);
    applyVolume();
    emit stateChanged();
}

QString AudioPlayer::silenceReason() const
{
    if (!m_feed)
        return tr("no audio");
    if (!m_deviceError.isEmpty())
        return m_deviceError;
    if (m_muted)
        return tr("muted");
    const double speed = m_clock.speed();
    if (speed < kMinSpeed - 1e-9 || speed > kMaxSpeed + 1e-9)
        return tr("muted: speed outside %1x-%2x").arg(kMinSpeed).arg(kMaxSpeed);
    return {};
}

void AudioPlayer::applyVolume()
{
    if (m_sink)
        m_sink->setVolume(silenceReason().isEmpty() ? m_volume : 0.0);
}

double AudioPlayer::heardTime() const
{
    if (!m_sink || !m_feed || m_sink->state() == QAudio::StoppedState)
        return std::nan("");
    // processedUSecs is the sound server's playback time of the stream (PulseAudio's
    // pa_stream_get_time): what has been played, not what has been handed over.
    return m_offset + double(m_startFrame + m_adjusted) / m_feed->rate()
        + double(m_sink->processedUSecs()) / 1e6 * m_tempo;
}

void AudioPlayer::startAt(double clockTime, double stopAfter)
{
    stop();
    if (!m_feed || !m_deviceError.isEmpty())
        return;
    const double speed = m_clock.speed();
    const bool stretch = speed >= kMinSpeed - 1e-9 && speed <= kMaxSpeed + 1e-9;
    QAudioFormat format;
    format.setSampleRate(m_feed->rate());
    format.setChannelCount(m_feed->outputChannels());
    format.setSampleFormat(QAudioFormat::Float);
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    if (!device.isFormatSupported(format)) {
        m_deviceError = tr("the audio device cannot play %1 Hz float").arg(m_feed->rate());
        emit stateChanged();
        return;
    }
    m_sink = std::make_unique<QAudioSink>(device, format);
    const qint64 frameBytes = m_feed->outputChannels() * qint64(sizeof(float));
    m_sink->setBufferSize(qint64(kBufferSeconds * m_feed->rate()) * frameBytes);
    // The sink starts playing once its buffer is full: feed from where the clock will be then.
    const double lead = stopAfter > 0.0 ? 0.0 : kBufferSeconds * speed;
    const qint64 frame = qint64(std::llround((clockTime + lead - m_offset) * m_feed->rate()));
    m_startFrame = frame;
    m_adjusted = 0;
    m_settleUntil = 0;
    m_bias = 0.0;
    m_biasTicks = 0;
    m_tempo = stretch ? speed : 1.0;
    m_feed->restart(frame, m_tempo,
                    stopAfter > 0.0 ? qint64(stopAfter * m_feed->rate()) : 0);
    applyVolume();
    m_sink->start(m_feed.get());
    m_playing = stopAfter <= 0.0;
}

void AudioPlayer::stop()
{
    if (m_sink) {
        m_sink->stop();
        m_sink.reset();
    }
    m_playing = false;
}

void AudioPlayer::onPlayingChanged(bool playing)
{
    if (playing)
        startAt(m_clock.time(), 0.0);
    else
        stop();
    emit stateChanged();
}

void AudioPlayer::onTimeChanged(double seconds)
{
    if (!m_feed)
        return;
    if (!m_clock.isPlaying()) {
        // A seek while paused: a short snippet from there (scrubbing).
        if (silenceReason().isEmpty())
            startAt(seconds, kSnippetSeconds);
        return;
    }
    // Until the sink has played its first buffer, what it holds says nothing about the time heard.
    if (m_sink && (m_sink->state() != QAudio::ActiveState || m_sink->processedUSecs() < qint64(2e6 * kBufferSeconds)))
        return;
    const double heard = heardTime();
    if (std::isnan(heard))
        return;
    // A jump of the clock (a seek or a loop while playing): start again from there.
    if (std::abs(seconds - heard) > kRestartSeconds + std::abs(m_bias)) {
        ++m_resyncs;
        startAt(seconds, 0.0);
        return;
    }
    // The server's playback time runs a constant latency ahead of the sound leaving the sink
    // (30-40 ms here, unknown in general), while the start is placed right by the lead: take the
    // difference of the first ticks as the reference and correct only what drifts from it.
    if (m_biasTicks < kBiasTicks) {
        m_bias += (heard - seconds) / kBiasTicks;
        ++m_biasTicks;
        return;
    }
    const double behind = seconds - (heard - m_bias);
    // A drift (an underrun on a loaded machine): move the feed without stopping the sink, then
    // wait until what the sink holds has played before judging again.
    if (std::abs(behind) > kResyncSeconds && m_sink->processedUSecs() >= m_settleUntil) {
        ++m_resyncs;
        const qint64 frames = qint64(std::llround(behind * m_feed->rate() / std::max(m_tempo, 1e-3)));
        m_feed->adjust(frames);
        m_adjusted += frames;
        m_settleUntil = m_sink->processedUSecs() + qint64(3e6 * kBufferSeconds);
    }
}

void AudioPlayer::onSpeedChanged(double)
{
    if (m_playing)
        startAt(m_clock.time(), 0.0);
    applyVolume();
    emit stateChanged();
}

}  // namespace aubs
