#pragma once
// Speech test material made on the spot with real tools: espeak-ng speaks sentences to WAV, sox
// converts, pads and measures them, ffmpeg muxes them into videos with known offsets. Each
// helper returns an empty string and sets `why` when a tool is missing or fails (the test then
// calls AUBS_SKIP_UNLESS_CI(why)).

#include <QDir>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>

namespace aubs::test {

// Runs a program to completion; false with `why` set when it is missing or fails.
inline bool runTool(const QString &program, const QStringList &arguments, QString *why, QByteArray *output = nullptr)
{
    const QString exe = QStandardPaths::findExecutable(program);
    if (exe.isEmpty()) {
        *why = program + QStringLiteral(" is not installed");
        return false;
    }
    QProcess p;
    p.setProcessChannelMode(output ? QProcess::SeparateChannels : QProcess::MergedChannels);
    p.start(exe, arguments);
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        *why = program + QStringLiteral(" ") + arguments.join(QLatin1Char(' ')) + QStringLiteral(" failed: ")
            + QString::fromUtf8(p.readAllStandardError() + p.readAllStandardOutput()).left(500);
        return false;
    }
    if (output)
        *output = p.readAllStandardOutput() + p.readAllStandardError();
    return true;
}

// A sentence spoken by espeak-ng (22,050 Hz mono 16-bit WAV).
inline QString speakSentence(const QDir &dir, const QString &name, const QString &text, QString *why)
{
    const QString path = dir.filePath(name);
    return runTool(QStringLiteral("espeak-ng"), {QStringLiteral("-w"), path, text}, why) ? path : QString();
}

// Three sentences with known silences around them, at `rate` Hz: 0.5 s of silence, sentence 1,
// 0.8 s, sentence 2, 1.0 s, sentence 3, 0.5 s (sox trims espeak's own leading and trailing
// silence first, so the speech spans are known from the parts' lengths).
inline QString speechWithPauses(const QDir &dir, QString *why, int rate = 48000)
{
    const QStringList sentences = {QStringLiteral("The quick brown fox jumps over the lazy dog."),
                                   QStringLiteral("Please read the sentence aloud."),
                                   QStringLiteral("Speak a little louder now.")};
    const QStringList pauses = {QStringLiteral("0.5"), QStringLiteral("0.8"), QStringLiteral("1.0"),
                                QStringLiteral("0.5")};
    QStringList parts;
    for (int i = 0; i < sentences.size(); ++i) {
        const QString spoken = speakSentence(dir, QStringLiteral("raw%1.wav").arg(i), sentences[i], why);
        if (spoken.isEmpty())
            return {};
        const QString trimmed = dir.filePath(QStringLiteral("part%1.wav").arg(i));
        // Trim silence below -50 dBFS at both ends, resample, pad with the pause before it (and
        // after the last one).
        QStringList args = {spoken, QStringLiteral("-r"), QString::number(rate), trimmed,
                            QStringLiteral("silence"), QStringLiteral("1"), QStringLiteral("0.005"),
                            QStringLiteral("-50d"), QStringLiteral("reverse"), QStringLiteral("silence"),
                            QStringLiteral("1"), QStringLiteral("0.005"), QStringLiteral("-50d"),
                            QStringLiteral("reverse"), QStringLiteral("pad"), pauses[i],
                            i + 1 == sentences.size() ? pauses[i + 1] : QStringLiteral("0")};
        if (!runTool(QStringLiteral("sox"), args, why))
            return {};
        parts << trimmed;
    }
    const QString out = dir.filePath(QStringLiteral("speech.wav"));
    return runTool(QStringLiteral("sox"), QStringList(parts) << out, why) ? out : QString();
}

// A video (test pattern, `seconds` long at 30 fps) whose audio is `audio` starting `offset`
// seconds after the first video frame, encoded with `audioCodec` ("aac", "pcm_s16le", ...).
inline QString videoWithAudio(const QDir &dir, const QString &name, const QString &audio, double offset,
                              const QString &audioCodec, double seconds, QString *why)
{
    const QString path = dir.filePath(name);
    const QStringList args = {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-y"),
                              QStringLiteral("-f"), QStringLiteral("lavfi"), QStringLiteral("-i"),
                              QStringLiteral("testsrc=size=160x120:rate=30:duration=%1").arg(seconds),
                              QStringLiteral("-itsoffset"), QString::number(offset, 'f', 3),
                              QStringLiteral("-i"), audio, QStringLiteral("-map"), QStringLiteral("0:v"),
                              QStringLiteral("-map"), QStringLiteral("1:a"), QStringLiteral("-c:v"),
                              QStringLiteral("libx264"), QStringLiteral("-pix_fmt"), QStringLiteral("yuv420p"),
                              QStringLiteral("-c:a"), audioCodec, path};
    return runTool(QStringLiteral("ffmpeg"), args, why) ? path : QString();
}

// `input` converted by ffmpeg with the given codec arguments (e.g. {"-c:a", "flac"}).
inline QString convertAudio(const QDir &dir, const QString &name, const QString &input, const QStringList &codec,
                            QString *why)
{
    const QString path = dir.filePath(name);
    QStringList args = {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-y"), QStringLiteral("-i"), input};
    args << codec << path;
    return runTool(QStringLiteral("ffmpeg"), args, why) ? path : QString();
}

}  // namespace aubs::test
