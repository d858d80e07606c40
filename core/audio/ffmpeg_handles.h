#pragma once
// Owning handles for FFmpeg's C objects, and the text of its error codes: private to core/audio.

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswresample/swresample.h>
}

#include <QCoreApplication>
#include <QString>
#include <memory>

namespace aubs::audio::detail {

// The translation context of core/audio's messages.
struct AudioText {
    Q_DECLARE_TR_FUNCTIONS(AudioDecoder)
};

struct FormatCloser {
    void operator()(AVFormatContext *c) const { avformat_close_input(&c); }
};
struct CodecCloser {
    void operator()(AVCodecContext *c) const { avcodec_free_context(&c); }
};
struct FrameCloser {
    void operator()(AVFrame *f) const { av_frame_free(&f); }
};
struct PacketCloser {
    void operator()(AVPacket *p) const { av_packet_free(&p); }
};
struct ResamplerCloser {
    void operator()(SwrContext *s) const { swr_free(&s); }
};
using FormatHandle = std::unique_ptr<AVFormatContext, FormatCloser>;
using CodecHandle = std::unique_ptr<AVCodecContext, CodecCloser>;
using FrameHandle = std::unique_ptr<AVFrame, FrameCloser>;
using PacketHandle = std::unique_ptr<AVPacket, PacketCloser>;
using ResamplerHandle = std::unique_ptr<SwrContext, ResamplerCloser>;

inline QString ffmpegError(int code)
{
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return QString::fromUtf8(text);
}

// Opens the container and reads its stream headers. Throws FileError.
FormatHandle openContainer(const QString &path);

// A stream time in seconds, or `fallback` when it is AV_NOPTS_VALUE.
inline double streamSeconds(const AVStream *s, int64_t ts, double fallback = 0.0)
{
    return ts == AV_NOPTS_VALUE ? fallback : double(ts) * av_q2d(s->time_base);
}

}  // namespace aubs::audio::detail
