#include "core/audio/audio_decoder.h"

#include "core/audio/ffmpeg_handles.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <algorithm>
#include <cstring>

extern "C" {
#include <libavutil/opt.h>
}

namespace aubs::audio {

using namespace detail;

struct AudioDecoder::State {
    QString path;
    AudioStreamInfo info;
    FormatHandle format;
    CodecHandle codec;
    ResamplerHandle resampler;
    PacketHandle packet{av_packet_alloc()};
    FrameHandle frame{av_frame_alloc()};
    AVStream *stream = nullptr;
    int64_t originTs = 0;  // the stream's first sample, in stream time base

    std::vector<float> block;    // the last decoded frame, interleaved float32
    qint64 blockStart = 0;       // its first sample frame
    qint64 nextDecoded = 0;      // sample frame of the next decoded frame (when not syncing)
    bool syncOnNextFrame = true; // place the next decoded frame by its timestamp (after open or a seek)
    qint64 position = 0;
    bool drained = false;        // the decoder has returned its last frame
    bool flushSent = false;
    int damaged = 0;

    qint64 blockFrames() const { return qint64(block.size()) / info.channels; }
    bool decodeNextFrame();
    void convert(qint64 start);
    void seekTo(qint64 target, double preroll);
    void openStream();
};

void AudioDecoder::State::openStream()
{
    format = openContainer(path);
    stream = format->streams[info.index];
    for (unsigned i = 0; i < format->nb_streams; ++i)
        if (int(i) != info.index)
            format->streams[i]->discard = AVDISCARD_ALL;
    originTs = stream->start_time == AV_NOPTS_VALUE ? 0 : stream->start_time;
    const AVCodec *decoder = avcodec_find_decoder(stream->codecpar->codec_id);
    codec.reset(avcodec_alloc_context3(decoder));
    if (!codec || avcodec_parameters_to_context(codec.get(), stream->codecpar) < 0)
        throw FileError(path, AudioText::tr("audio stream %1: cannot set up its decoder").arg(info.index));
    codec->pkt_timebase = stream->time_base;
    if (const int rc = avcodec_open2(codec.get(), decoder, nullptr); rc < 0)
        throw FileError(path, AudioText::tr("audio stream %1: cannot open the %2 decoder (%3)")
                                  .arg(info.index).arg(info.codec, ffmpegError(rc)));
}

AudioDecoder::AudioDecoder(const QString &path, int streamIndex) : d(std::make_unique<State>())
{
    d->path = path;
    const AudioProbe probe = probeAudio(path);
    const AudioStreamInfo *chosen = nullptr;
    for (const AudioStreamInfo &s : probe.streams)
        if (streamIndex < 0 ? &s == &probe.streams[size_t(std::max(probe.bestStream, 0))] : s.index == streamIndex)
            chosen = &s;
    if (probe.streams.empty())
        throw FileError(path, AudioText::tr("has no audio stream"));
    if (!chosen)
        throw FileError(path, AudioText::tr("has no audio stream %1").arg(streamIndex));
    d->info = *chosen;
    if (!d->info.decodable)
        throw FileError(path, AudioText::tr("audio stream %1: this build of FFmpeg has no decoder for %2")
                                  .arg(d->info.index).arg(d->info.codecLongName));
    if (d->info.sampleRate <= 0 || d->info.sampleRate > kMaxSampleRate)
        throw FileError(path, AudioText::tr("audio stream %1: sample rate %2 Hz; expected 1 to %3 Hz")
                                  .arg(d->info.index).arg(d->info.sampleRate).arg(kMaxSampleRate));
    if (d->info.channels <= 0 || d->info.channels > kMaxChannels)
        throw FileError(path, AudioText::tr("audio stream %1: %2 channels; expected 1 to %3")
                                  .arg(d->info.index).arg(d->info.channels).arg(kMaxChannels));

    d->openStream();
    if (!d->packet || !d->frame)
        throw std::bad_alloc();
}

AudioDecoder::~AudioDecoder() = default;

const QString &AudioDecoder::path() const { return d->path; }
const AudioStreamInfo &AudioDecoder::info() const { return d->info; }
qint64 AudioDecoder::position() const { return d->position; }
int AudioDecoder::damagedPackets() const { return d->damaged; }

bool AudioDecoder::atEnd() const
{
    return d->drained && d->position >= d->blockStart + d->blockFrames();
}

// Decodes the next frame of the stream into `block`. False at the end of the stream.
bool AudioDecoder::State::decodeNextFrame()
{
    while (!drained) {
        const int got = avcodec_receive_frame(codec.get(), frame.get());
        if (got == 0) {
            const int64_t pts = frame->best_effort_timestamp;
            qint64 start = nextDecoded;
            if (syncOnNextFrame && pts != AV_NOPTS_VALUE)
                start = av_rescale_q(pts - originTs, stream->time_base, AVRational{1, info.sampleRate});
            syncOnNextFrame = false;
            convert(start);
            av_frame_unref(frame.get());
            return true;
        }
        if (got == AVERROR_EOF) {
            drained = true;
            break;
        }
        if (got != AVERROR(EAGAIN)) {  // a frame the decoder could not produce: skip it
            ++damaged;
            continue;
        }
        // The decoder wants input.
        if (flushSent) {
            drained = true;
            break;
        }
        const int rc = av_read_frame(format.get(), packet.get());
        if (rc < 0) {  // end of file, or a read error that ends it (a truncated file)
            avcodec_send_packet(codec.get(), nullptr);
            flushSent = true;
            continue;
        }
        if (packet->stream_index == stream->index && avcodec_send_packet(codec.get(), packet.get()) < 0)
            ++damaged;
        av_packet_unref(packet.get());
    }
    return false;
}

void AudioDecoder::State::convert(qint64 start)
{
    if (frame->ch_layout.nb_channels != info.channels)
        throw FileError(path, AudioText::tr("audio stream %1: the channel count changes from %2 to %3 mid-stream")
                                  .arg(info.index).arg(info.channels).arg(frame->ch_layout.nb_channels));
    if (frame->sample_rate != info.sampleRate)
        throw FileError(path, AudioText::tr("audio stream %1: the sample rate changes from %2 to %3 Hz mid-stream")
                                  .arg(info.index).arg(info.sampleRate).arg(frame->sample_rate));
    if (!resampler) {
        // Only the sample format changes (to interleaved float32): no rate conversion, no delay.
        SwrContext *raw = nullptr;
        if (swr_alloc_set_opts2(&raw, &frame->ch_layout, AV_SAMPLE_FMT_FLT, frame->sample_rate, &frame->ch_layout,
                                AVSampleFormat(frame->format), frame->sample_rate, 0, nullptr) < 0
            || swr_init(raw) < 0) {
            swr_free(&raw);
            throw FileError(path, AudioText::tr("audio stream %1: cannot convert its samples to float").arg(info.index));
        }
        resampler.reset(raw);
    }
    block.resize(size_t(frame->nb_samples) * size_t(info.channels));
    auto *out = reinterpret_cast<uint8_t *>(block.data());
    const int converted = swr_convert(resampler.get(), &out, frame->nb_samples,
                                      const_cast<const uint8_t **>(frame->extended_data), frame->nb_samples);
    if (converted < 0)
        throw FileError(path, AudioText::tr("audio stream %1: sample conversion failed (%2)").arg(info.index).arg(ffmpegError(converted)));
    block.resize(size_t(converted) * size_t(info.channels));
    blockStart = start;
    nextDecoded = start + converted;
}

qint64 AudioDecoder::read(std::vector<float> &out, qint64 frames)
{
    const int ch = d->info.channels;
    qint64 done = 0;
    while (done < frames) {
        const qint64 blockEnd = d->blockStart + d->blockFrames();
        if (d->position >= d->blockStart && d->position < blockEnd) {
            const qint64 n = std::min(frames - done, blockEnd - d->position);
            const float *from = d->block.data() + (d->position - d->blockStart) * ch;
            out.insert(out.end(), from, from + n * ch);
            d->position += n;
            done += n;
            continue;
        }
        if (d->position < d->blockStart) {  // the stream starts later than asked: silence until it does
            const qint64 n = std::min(frames - done, d->blockStart - d->position);
            out.insert(out.end(), size_t(n * ch), 0.0f);
            d->position += n;
            done += n;
            continue;
        }
        if (!d->decodeNextFrame())
            break;
    }
    return done;
}

void AudioDecoder::State::seekTo(qint64 target, double preroll)
{
    const qint64 from = target - qint64(preroll * info.sampleRate);
    if (from <= 0) {
        // Back to the start by opening the file again: the first packets carry the encoder's
        // priming (skip samples, edit lists, LAME's delay), which demuxers and decoders treat as
        // such only when read from the start of a fresh file.
        openStream();
    } else {
        const int64_t wanted = originTs + av_rescale_q(from, AVRational{1, info.sampleRate}, stream->time_base);
        if (av_seek_frame(format.get(), stream->index, wanted, AVSEEK_FLAG_BACKWARD) < 0)
            av_seek_frame(format.get(), stream->index, originTs, AVSEEK_FLAG_BACKWARD);
        avcodec_flush_buffers(codec.get());
    }
    block.clear();
    blockStart = 0;
    syncOnNextFrame = true;
    drained = false;
    flushSent = false;
}

void AudioDecoder::seek(qint64 frame)
{
    frame = std::max<qint64>(0, frame);
    if (frame == d->position)
        return;
    const qint64 blockEnd = d->blockStart + d->blockFrames();
    if (frame > d->position && frame < blockEnd + qint64(kPrerollSeconds * d->info.sampleRate)) {
        std::vector<float> skipped;  // close ahead: reading on is cheaper than a seek
        while (d->position < frame && read(skipped, std::min<qint64>(frame - d->position, 4096)) > 0)
            skipped.clear();
        return;
    }
    // Seek before the target; if the landing frame still starts after it, seek further back.
    for (double preroll = kPrerollSeconds;; preroll *= 4) {
        d->seekTo(frame, preroll);
        if (!d->decodeNextFrame() || d->blockStart <= frame || frame - preroll * d->info.sampleRate <= 0)
            break;
    }
    d->position = std::max<qint64>(0, std::min(frame, d->blockStart + d->blockFrames()));
    std::vector<float> skipped;
    while (d->position < frame && read(skipped, std::min<qint64>(frame - d->position, 4096)) > 0)
        skipped.clear();
    d->position = frame;
}

void mixToMono(const float *interleaved, qint64 frames, int channels, float *out)
{
    if (channels == 1) {
        std::memcpy(out, interleaved, size_t(frames) * sizeof(float));
        return;
    }
    const float scale = 1.0f / float(channels);
    for (qint64 i = 0; i < frames; ++i) {
        float sum = 0.0f;
        for (int c = 0; c < channels; ++c)
            sum += interleaved[i * channels + c];
        out[i] = sum * scale;
    }
}

}  // namespace aubs::audio
