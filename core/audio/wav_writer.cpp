#include "core/audio/wav_writer.h"

#include "core/audio/audio_decoder.h"
#include "core/audio/ffmpeg_handles.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"

#include <QFile>
#include <QtEndian>

namespace aubs::audio {

namespace {

QByteArray header(int rate, int channels, quint64 dataBytes)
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
    const quint32 bytesPerFrame = quint32(channels) * 4u;
    h.append("RIFF");
    u32(quint32(4 + 26 + 12 + 8 + dataBytes));
    h.append("WAVEfmt ");
    u32(18);
    u16(3);  // WAVE_FORMAT_IEEE_FLOAT
    u16(quint16(channels));
    u32(quint32(rate));
    u32(quint32(rate) * bytesPerFrame);
    u16(quint16(bytesPerFrame));
    u16(32);
    u16(0);  // cbSize
    h.append("fact");
    u32(4);
    u32(quint32(dataBytes / bytesPerFrame));
    h.append("data");
    u32(quint32(dataBytes));
    return h;
}

void writeAll(QFile &f, const char *data, qint64 size)
{
    if (f.write(data, size) != size)
        throw FileError(f.fileName(), detail::AudioText::tr("cannot write: %1").arg(f.errorString()));
}

}  // namespace

qint64 writeWav(AudioDecoder &decoder, const QString &path, const Progress &progress)
{
    const int rate = decoder.sampleRate();
    const int channels = decoder.channels();
    constexpr quint64 kRiffLimit = 0xFFFFFFFFull - 64;
    AtomicOutput output(path);
    QFile f(output.writePath());
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        throw FileError(path, detail::AudioText::tr("cannot write: %1").arg(f.errorString()));
    writeAll(f, header(rate, channels, 0).constData(), header(rate, channels, 0).size());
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
        const QByteArray h = header(rate, channels, dataBytes);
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
