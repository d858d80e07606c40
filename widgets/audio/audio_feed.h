#pragma once
// The QIODevice a QAudioSink pulls from: an AudioDecoder read from a sample position on, as
// interleaved float32 (mono or stereo: more channels are mixed to mono), through SoundTouch when
// the tempo is not 1. Private to AudioPlayer.

#include "core/audio/audio_decoder.h"

#include <QIODevice>
#include <SoundTouch.h>
#include <memory>

namespace aubs {

class AudioFeed : public QIODevice {
    Q_OBJECT
public:
    AudioFeed(const QString &path, int streamIndex);

    int rate() const { return m_decoder.sampleRate(); }
    int outputChannels() const { return m_out; }

    // Restarts at stream sample `frame` with the given tempo; stops after `maxFrames` output
    // frames (a scrubbing snippet) when > 0.
    void restart(qint64 frame, double tempo, qint64 maxFrames = 0);
    // Moves the feed without stopping the sink: skips `frames` stream samples (> 0, the sound
    // is late) or inserts -frames frames of silence (< 0, early).
    void adjust(qint64 frames);
    // The stream position (in stream samples) of the next output sample: where the feed is.
    double streamPosition() const;

    bool isSequential() const override { return true; }
    qint64 bytesAvailable() const override { return 1 << 20; }

protected:
    qint64 readData(char *data, qint64 maxSize) override;
    qint64 writeData(const char *, qint64) override { return -1; }

private:
    // Up to `frames` decoded output frames (mixed to mono when needed); *got says how many.
    const float *decode(qint64 frames, qint64 *got);

    audio::AudioDecoder m_decoder;
    soundtouch::SoundTouch m_stretch;
    int m_in = 1;   // stream channels
    int m_out = 1;  // output channels (1 or 2)
    double m_tempo = 1.0;
    double m_position = 0.0;  // stream samples of the output so far, from the restart point
    qint64 m_remaining = 0;   // output frames left in a snippet (when m_limited)
    qint64 m_startSilence = 0;  // output frames of silence before the stream starts
    bool m_limited = false;
    std::vector<float> m_block;
    std::vector<float> m_mixed;
};

}  // namespace aubs
