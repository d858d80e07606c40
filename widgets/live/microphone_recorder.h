#pragma once
// Records the microphone into a take: Qt Multimedia's QAudioSource on the default input (16-bit
// PCM) into TAKE_DIR/audio/audio.wav, and per block read the host clock of its arrival
// (audio_blocks.csv: `first_frame,host_ns`, host_clock.h), so that the audio lines up with the
// take's blend-shape rows and the camera's frames. Here and not in core: Qt Multimedia needs Qt Gui.
//
// The WAV grows while recording (the exception to atomic writes): its RIFF and data sizes read
// 0xFFFFFFFF (streaming, as FFmpeg and sox accept) until stop() writes them, so a killed studio
// leaves a readable file. A device that fails stops the audio with a message, never the take.

#include <QAudioFormat>
#include <QFile>
#include <QObject>
#include <memory>

class QAudioSource;
class QIODevice;

namespace aubs {

class MicrophoneRecorder : public QObject {
    Q_OBJECT
public:
    // Opens dir/audio.wav and dir/audio_blocks.csv; throws FileError when they cannot be written.
    explicit MicrophoneRecorder(const QString &dir, QObject *parent = nullptr);
    ~MicrophoneRecorder() override;

    // Starts on the default input; false with the reason when there is none or it fails.
    bool start(QString *error);
    // Stops and completes the WAV; the stream's message (empty when it ran until stopped).
    QString stop();

    qint64 frames() const { return m_bytes / qMax(1, m_format.bytesPerFrame()); }
    const QAudioFormat &format() const { return m_format; }
    QString wavPath() const;
    QString blocksPath() const;

signals:
    void message(const QString &text);

private:
    void readAvailable();
    void fail(const QString &why);

    QString m_dir, m_message;
    QAudioFormat m_format;
    std::unique_ptr<QAudioSource> m_source;
    QIODevice *m_input = nullptr;
    QFile m_wav, m_blocks;
    qint64 m_bytes = 0;
};

}  // namespace aubs
