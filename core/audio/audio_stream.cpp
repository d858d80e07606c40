#include "core/audio/audio_stream.h"

#include "core/audio/ffmpeg_handles.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace aubs::audio {

namespace detail {

FormatHandle openContainer(const QString &path)
{
    if (!QFileInfo(path).isFile())
        throw FileError(path, AudioText::tr("no such file"));
    AVFormatContext *raw = nullptr;
    const QByteArray local = QFileInfo(path).absoluteFilePath().toLocal8Bit();
    if (const int rc = avformat_open_input(&raw, local.constData(), nullptr, nullptr); rc < 0)
        throw FileError(path, AudioText::tr("not a media file FFmpeg can open (%1)")
                                  .arg(ffmpegError(rc)));
    FormatHandle format(raw);
    if (const int rc = avformat_find_stream_info(format.get(), nullptr); rc < 0)
        throw FileError(path, AudioText::tr("cannot read the stream headers (%1)")
                                  .arg(ffmpegError(rc)));
    return format;
}

}  // namespace detail

AudioProbe probeAudio(const QString &path)
{
    using namespace detail;
    const FormatHandle format = openContainer(path);
    AudioProbe probe;
    probe.path = path;
    const double fileDuration = format->duration == AV_NOPTS_VALUE ? 0.0 : double(format->duration) / AV_TIME_BASE;
    for (unsigned i = 0; i < format->nb_streams; ++i) {
        const AVStream *s = format->streams[i];
        if (s->codecpar->codec_type == AVMEDIA_TYPE_VIDEO && !(s->disposition & AV_DISPOSITION_ATTACHED_PIC)
            && !probe.hasVideo) {
            probe.hasVideo = true;
            probe.videoStartTime = streamSeconds(s, s->start_time);
        }
    }
    const int best = av_find_best_stream(format.get(), AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
    for (unsigned i = 0; i < format->nb_streams; ++i) {
        const AVStream *s = format->streams[i];
        if (s->codecpar->codec_type != AVMEDIA_TYPE_AUDIO)
            continue;
        AudioStreamInfo info;
        info.index = int(i);
        const AVCodecDescriptor *descriptor = avcodec_descriptor_get(s->codecpar->codec_id);
        info.codec = descriptor ? QString::fromUtf8(descriptor->name) : QStringLiteral("unknown");
        info.codecLongName = descriptor && descriptor->long_name ? QString::fromUtf8(descriptor->long_name) : info.codec;
        info.decodable = avcodec_find_decoder(s->codecpar->codec_id) != nullptr;
        info.sampleRate = s->codecpar->sample_rate;
        info.channels = s->codecpar->ch_layout.nb_channels;
        info.startTime = streamSeconds(s, s->start_time);
        info.duration = streamSeconds(s, s->duration, fileDuration);
        info.offsetToVideo = probe.hasVideo ? info.startTime - probe.videoStartTime : 0.0;
        if (int(i) == best)
            probe.bestStream = int(probe.streams.size());
        probe.streams.push_back(info);
    }
    return probe;
}

}  // namespace aubs::audio
