#include "core/audio/wav_writer.h"

#include "core/audio/audio_decoder.h"
#include "core/audio/ffmpeg_handles.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"

#include <QFile>
#include <QtEndian>

namespace aubs::audio {

namespace {

void writeAll(QFile &f, const char *data, qint64 size)
{
    if (f.write(data, size) != size)
        throw FileError(f.fileName(), detail::AudioText::tr("cannot write: %1").arg(f.errorString()));
}

}  // namespace

QByteArray wavHeader(int rate, int channels, quint64 dataBytes, WavSamples samples)
{
    QByteArray h;
    auto u32 = [&](quint32 v) {
        const quint32 le = qToLittleEndian(v);
        h.append(reinterpret_cast<const char *>(&le), 4);
    };
    auto u16 = [&](quint16 v) {
        const quint16 le = qToLittleEndian(v);
        h.append(reinterpret_cast<const char *>(&le), 2);
    };
    const bool isFloat = samples == WavSamples::Float32;
    const quint32 bytesPerSample = isFloat ? 4u : 2u;
    const quint32 bytesPerFrame = quint32(channels) * bytesPerSample;
    h.append("RIFF");
    u32(quint32((isFloat ? 4 + 26 + 12 + 8 : 4 + 24 + 8) + dataBytes));
    h.append("WAVEfmt ");
    u32(isFloat ? 18 : 16);
    u16(isFloat ? 3 : 1);  // WAVE_FORMAT_IEEE_FLOAT or WAVE_FORMAT_PCM
    u16(quint16(channels));
    u32(quint32(rate));
    u32(quint32(rate) * bytesPerFrame);
    u16(quint16(bytesPerFrame));
    u16(quint16(bytesPerSample * 8));
    if (isFloat) {
        u16(0);  // cbSize
        h.append("fact");
        u32(4);
        u32(bytesPerFrame ? quint32(dataBytes / bytesPerFrame) : 0u);
    }
    h.append("data");
    u32(quint32(dataBytes));
    return h;
}

qint64 writeWav(AudioDecoder &decoder, const QString &path, const Progress &progress)
{
    const int rate = decoder.sampleRate();
    const int channels = decoder.channels();
    constexpr quint64 kRiffLimit = 0xFFFFFFFFull - 64;
    AtomicOutput output(path);
    QFile f(output.writePath());
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        throw FileError(path, detail::AudioText::tr("cannot write: %1").arg(f.errorString()));
    const QByteArray placeholder = wavHeader(rate, channels, 0, WavSamples::Float32);
    writeAll(f, placeholder.constData(), placeholder.size());
    std::vector<float> block;
    quint64 dataBytes = 0;
    qint64 frames = 0;
    for (;;) {
        block.clear();
        const qint64 n = decoder.read(block, 65536);
        if (n == 0)
            break;
        const qint64 bytes = qint64(block.size() * sizeof(float));
        if (dataBytes + quint64(bytes) > kRiffLimit)
            throw FileError(path, detail::AudioText::tr("more than 4 GiB of samples: a WAV file cannot hold them; "
                                                        "write a part of the stream instead"));
        writeAll(f, reinterpret_cast<const char *>(block.data()), bytes);
        dataBytes += quint64(bytes);
        frames += n;
        if (progress && !progress(double(frames) / rate))
            throw Cancelled{};
    }
    if (!f.isSequential()) {
        const QByteArray h = wavHeader(rate, channels, dataBytes, WavSamples::Float32);
        if (!f.seek(0))
            throw FileError(path, detail::AudioText::tr("cannot write: %1").arg(f.errorString()));
        writeAll(f, h.constData(), h.size());
    }
    f.close();
    if (f.error() != QFileDevice::NoError)
        throw FileError(path, detail::AudioText::tr("cannot write: %1").arg(f.errorString()));
    output.commit();
    return frames;
}

}  // namespace aubs::audio
