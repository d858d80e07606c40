#pragma once
// Decoding one audio stream of a video or audio file to float32 at the file's own rate, with
// FFmpeg's libraries (libavformat, libavcodec, libswresample), headless.
//
// It is a streaming reader: read() hands out the next block of sample frames (interleaved, every
// channel kept), so a 10-hour file is never held in memory; what a caller keeps (a peak cache,
// 10 ms loudness frames) is bounded by its own resolution, not by the file.
//
// Sample frames are numbered from the stream's start: frame 0 plays at info().startTime on the
// container's clock, info().offsetToVideo seconds after the video's first frame. A seek(n) makes
// the next read() start exactly at frame n: FFmpeg seeks to a packet at least kPrerollSeconds
// before it (codecs such as AAC and Opus need the preceding packets to decode a packet right),
// decodes forward and drops what lies before n, finding where it landed from the first decoded
// frame's timestamp. That is sample-exact wherever the container's time base resolves a sample
// (mp4, mov, WAV, FLAC, Ogg: 1/rate); Matroska's millisecond time base leaves up to half a
// millisecond. Reading on from the current position never seeks. After the first frame, frames
// are counted, not placed by their timestamps, so rounded timestamps cannot open gaps or overlaps.
//
// Bad input is a FileError naming the file: no audio stream, a codec this build cannot decode, a
// sample rate of 0 (or above kMaxSampleRate), no channels or more than kMaxChannels, a channel
// count that changes mid-stream. A damaged packet in the middle is skipped and counted
// (damagedPackets()); a truncated file ends early (position() tells where).

#include "core/audio/audio_stream.h"

#include <QString>
#include <memory>
#include <vector>

namespace aubs::audio {

class AudioDecoder {
public:
    static constexpr double kPrerollSeconds = 0.25;

    // Opens the stream FFmpeg picks as the best audio stream, or the container stream `streamIndex`.
    explicit AudioDecoder(const QString &path, int streamIndex = -1);
    ~AudioDecoder();
    AudioDecoder(const AudioDecoder &) = delete;
    AudioDecoder &operator=(const AudioDecoder &) = delete;

    const QString &path() const;
    const AudioStreamInfo &info() const;
    int sampleRate() const { return info().sampleRate; }
    int channels() const { return info().channels; }

    // Appends up to `frames` sample frames (channels() floats each, interleaved) to `out` and
    // returns how many; fewer only at the end of the stream.
    qint64 read(std::vector<float> &out, qint64 frames);
    // The next read() starts at sample frame `frame` (>= 0).
    void seek(qint64 frame);
    // The sample frame the next read() starts at.
    qint64 position() const;
    bool atEnd() const;
    int damagedPackets() const;

private:
    struct State;
    std::unique_ptr<State> d;
};

// The mean of the channels of `frames` interleaved sample frames: out[i] for i < frames.
void mixToMono(const float *interleaved, qint64 frames, int channels, float *out);

}  // namespace aubs::audio
