#include "widgets/live/microphone_recorder.h"

#include "core/io/file_error.h"
#include "core/live/host_clock.h"

#include <QAudioDevice>
#include <QAudioSource>
#include <QDir>
#include <QMediaDevices>
#include <QtEndian>
#include <cstring>

namespace aubs {

namespace {

QByteArray wavHeader(const QAudioFormat &f, quint32 dataBytes)
{
    QByteArray h(44, '\0');
    char *p = h.data();
    const auto u32 = [&](int at, quint32 v) { qToLittleEndian(v, p + at); };
    const auto u16 = [&](int at, quint16 v) { qToLittleEndian(v, p + at); };
    std::memcpy(p, "RIFF", 4);
    u32(4, dataBytes == 0xFFFFFFFFu ? 0xFFFFFFFFu : 36 + dataBytes);
    std::memcpy(p + 8, "WAVEfmt ", 8);
    u32(16, 16);
    u16(20, 1);  // PCM
    u16(22, quint16(f.channelCount()));
    u32(24, quint32(f.sampleRate()));
    u32(28, quint32(f.sampleRate() * f.bytesPerFrame()));
    u16(32, quint16(f.bytesPerFrame()));
    u16(34, quint16(f.bytesPerSample() * 8));
    std::memcpy(p + 36, "data", 4);
    u32(40, dataBytes);
    return h;
}

}  // namespace

MicrophoneRecorder::MicrophoneRecorder(const QString &dir, QObject *parent) : QObject(parent), m_dir(dir)
{
    if (!QDir().mkpath(dir))
        throw FileError(dir, tr("cannot create the folder"));
    m_wav.setFileName(wavPath());
    m_blocks.setFileName(blocksPath());
    if (!m_wav.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        throw FileError(wavPath(), tr("cannot write: %1").arg(m_wav.errorString()));
    if (!m_blocks.open(QIODevice::WriteOnly | QIODevice::Unbuffered) || m_blocks.write("first_frame,host_ns\n") < 0)
        throw FileError(blocksPath(), tr("cannot write: %1").arg(m_blocks.errorString()));
}

MicrophoneRecorder::~MicrophoneRecorder()
{
    stop();
}

QString MicrophoneRecorder::wavPath() const { return QDir(m_dir).filePath(QStringLiteral("audio.wav")); }
QString MicrophoneRecorder::blocksPath() const { return QDir(m_dir).filePath(QStringLiteral("audio_blocks.csv")); }

bool MicrophoneRecorder::start(QString *error)
{
    const QAudioDevice device = QMediaDevices::defaultAudioInput();
    if (device.isNull()) {
        *error = tr("no microphone (no audio input device)");
        return false;
    }
    m_format = device.preferredFormat();
    m_format.setSampleFormat(QAudioFormat::Int16);
    if (!device.isFormatSupported(m_format)) {
        *error = tr("the microphone %1 records no 16-bit PCM").arg(device.description());
        return false;
    }
    if (m_wav.write(wavHeader(m_format, 0xFFFFFFFFu)) != 44) {
        *error = tr("%1: cannot write: %2").arg(wavPath(), m_wav.errorString());
        return false;
    }
    m_source = std::make_unique<QAudioSource>(device, m_format);
    m_input = m_source->start();
    if (!m_input || m_source->error() != QAudio::NoError) {
        *error = tr("the microphone %1 does not start (error %2)").arg(device.description()).arg(int(m_source->error()));
        return false;
    }
    connect(m_input, &QIODevice::readyRead, this, &MicrophoneRecorder::readAvailable);
    return true;
}

void MicrophoneRecorder::readAvailable()
{
    if (!m_input)
        return;
    const qint64 stamp = live::hostClockNs();
    const QByteArray data = m_input->readAll();
    if (data.isEmpty())
        return;
    const QByteArray line = QByteArray::number(frames()) + ',' + QByteArray::number(stamp) + '\n';
    if (m_blocks.write(line) != line.size() || m_wav.write(data) != data.size())
        return fail(tr("%1: cannot write: %2; audio stopped, the take goes on").arg(m_dir, m_wav.errorString()));
    m_bytes += data.size();
    if (m_source->error() != QAudio::NoError)
        fail(tr("the microphone failed (error %1): audio stopped, the take goes on").arg(int(m_source->error())));
}

void MicrophoneRecorder::fail(const QString &why)
{
    m_message = why;
    emit message(why);
    if (m_source)
        m_source->stop();
    m_input = nullptr;
}

QString MicrophoneRecorder::stop()
{
    if (m_source) {
        readAvailable();
        m_source->stop();
        m_source.reset();
        m_input = nullptr;
    }
    if (m_wav.isOpen()) {
        if (m_bytes >= 0 && m_wav.size() >= 44 && m_wav.seek(0))
            m_wav.write(wavHeader(m_format, quint32(std::min<qint64>(m_bytes, 0xFFFFFFF0))));
        m_wav.close();
    }
    m_blocks.close();
    return m_message;
}

}  // namespace aubs
