#include "widgets/audio/audio_feed.h"

#include <algorithm>
#include <cstring>

namespace aubs {

AudioFeed::AudioFeed(const QString &path, int streamIndex) : m_decoder(path, streamIndex)
{
    m_in = m_decoder.channels();
    m_out = m_in <= 2 ? m_in : 1;
    m_stretch.setSampleRate(uint(m_decoder.sampleRate()));
    m_stretch.setChannels(uint(m_out));
    open(QIODevice::ReadOnly);
}

void AudioFeed::restart(qint64 frame, double tempo, qint64 maxFrames)
{
    m_decoder.seek(std::max<qint64>(0, frame));
    m_position = double(frame);
    m_tempo = tempo;
    m_stretch.clear();
    m_stretch.setTempo(tempo);
    m_limited = maxFrames > 0;
    m_remaining = maxFrames;
    m_startSilence = frame < 0 ? -frame : 0;
}

void AudioFeed::adjust(qint64 frames)
{
    if (frames < 0) {
        m_startSilence += -frames;
        return;
    }
    m_stretch.clear();
    m_decoder.seek(m_decoder.position() + frames);
    m_position += double(frames);
}

double AudioFeed::streamPosition() const
{
    return m_position;
}

const float *AudioFeed::decode(qint64 frames, qint64 *got)
{
    m_block.clear();
    *got = m_decoder.read(m_block, frames);
    if (m_in == m_out)
        return m_block.data();
    m_mixed.resize(size_t(*got));
    audio::mixToMono(m_block.data(), *got, m_in, m_mixed.data());
    return m_mixed.data();
}

qint64 AudioFeed::readData(char *data, qint64 maxSize)
{
    const qint64 frameBytes = qint64(m_out * sizeof(float));
    qint64 frames = maxSize / frameBytes;
    if (m_limited)
        frames = std::min(frames, m_remaining);
    if (frames <= 0) {
        if (m_limited) {
            std::memset(data, 0, size_t(maxSize / frameBytes * frameBytes));
            return maxSize / frameBytes * frameBytes;  // silence after a snippet
        }
        return 0;
    }
    auto *out = reinterpret_cast<float *>(data);
    qint64 done = 0;
    // Before the stream's first sample (negative positions): silence.
    if (m_startSilence > 0) {
        const qint64 n = std::min(frames, m_startSilence);
        std::memset(out, 0, size_t(n * frameBytes));
        m_startSilence -= n;
        m_position += double(n);
        done += n;
    }
    while (done < frames) {
        qint64 n = 0;
        if (m_tempo == 1.0) {
            const float *src = decode(frames - done, &n);
            if (n == 0)
                break;
            std::memcpy(out + done * m_out, src, size_t(n * frameBytes));
            m_position += double(n);
        } else {
            n = qint64(m_stretch.receiveSamples(out + done * m_out, uint(frames - done)));
            if (n == 0) {
                qint64 got = 0;
                const float *src = decode(1024, &got);
                if (got == 0)
                    break;
                m_stretch.putSamples(src, uint(got));
                continue;
            }
            m_position += double(n) * m_tempo;
        }
        done += n;
    }
    if (done < frames) {  // the stream ended: silence, so the sink keeps its clock running
        std::memset(out + done * m_out, 0, size_t((frames - done) * frameBytes));
        m_position += double(frames - done) * m_tempo;
        done = frames;
    }
    if (m_limited)
        m_remaining -= done;
    return done * frameBytes;
}

}  // namespace aubs
