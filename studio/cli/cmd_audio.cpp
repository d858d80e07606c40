// aubs audio: the speech measures of a video's (or an audio file's) audio stream: loudness per
// 10 ms (RMS dBFS and EBU R128 momentary loudness) as CSV, voice activity as an ELAN tier
// "speech" (for --include speech in metrics and reports), and the decoded stream as a float WAV.

#include "cli_support.h"

#include "core/annotation/eaf.h"
#include "core/audio/audio_decoder.h"
#include "core/audio/loudness_csv.h"
#include "core/audio/speech_measures.h"
#include "core/audio/wav_writer.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QUrl>

namespace {

using namespace aubs;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::audio)
};

double dbOption(const QCommandLineParser &parser, const QString &name)
{
    if (!parser.isSet(name))
        return std::numeric_limits<double>::quiet_NaN();
    bool ok = false;
    const double v = parser.value(name).toDouble(&ok);
    if (!ok || v > 0.0 || v < audio::kSilenceDb)
        throw cli::UsageError(Text::tr("--%1 needs a level in dBFS between -120 and 0").arg(name));
    return v;
}

annotation::AnnotationSet speechSet(const QString &media, const annotation::Tier &tier)
{
    annotation::AnnotationSet set;
    set.eaf.author = QStringLiteral("aubs audio");
    annotation::MediaDescriptor m;
    m.url = QUrl::fromLocalFile(QFileInfo(media).absoluteFilePath()).toString();
    m.relativeUrl = QStringLiteral("./") + QFileInfo(media).fileName();
    m.mimeType = media.endsWith(QLatin1String(".wav"), Qt::CaseInsensitive) ? QStringLiteral("audio/x-wav")
                                                                            : QStringLiteral("video/mp4");
    set.media.append(m);
    set.addTier(tier);
    return set;
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("in"), Text::tr("The video or audio file."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("stream"), Text::tr("The container's audio stream index (default: FFmpeg's best)."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("loudness"), Text::tr("Write time,rms_dbfs,momentary_lufs per 10 ms frame."),
                      QStringLiteral("OUT.csv")});
    parser.addOption({QStringLiteral("vad"), Text::tr("Write the voice activity as the tier \"speech\"."), QStringLiteral("OUT.eaf")});
    parser.addOption({QStringLiteral("wav"), Text::tr("Write the decoded stream as 32-bit float WAV."), QStringLiteral("OUT.wav")});
    parser.addOption({QStringLiteral("onset-db"), Text::tr("Voice activity onset level (default: from the file)."),
                      QStringLiteral("dBFS")});
    parser.addOption({QStringLiteral("release-db"), Text::tr("Voice activity release level (default: onset - 6 dB)."),
                      QStringLiteral("dBFS")});
    parser.addOption({QStringLiteral("json"), Text::tr("Print the summary as JSON.")});
    cli::parseOrExit(parser, QStringLiteral("audio"),
                     Text::tr("Measures the audio stream of FILE: overall RMS and peak level (dBFS), EBU R128 integrated loudness\n"
                        "(LUFS) and loudness range (LU), and voice activity (energy with hysteresis). Times are on the\n"
                        "recording's clock: the stream's start relative to the video's first frame is added."),
                     args);
    const QString in = parser.value(QStringLiteral("in"));
    if (in.isEmpty())
        throw cli::UsageError(Text::tr("no --in FILE given (see --help)"));
    int stream = -1;
    if (parser.isSet(QStringLiteral("stream"))) {
        bool ok = false;
        stream = parser.value(QStringLiteral("stream")).toInt(&ok);
        if (!ok || stream < 0)
            throw cli::UsageError(Text::tr("--stream needs a stream index >= 0"));
    }
    audio::VoiceActivityOptions vadOptions;
    vadOptions.onsetDb = dbOption(parser, QStringLiteral("onset-db"));
    vadOptions.releaseDb = dbOption(parser, QStringLiteral("release-db"));
    const QStringList outputs = {parser.value(QStringLiteral("loudness")), parser.value(QStringLiteral("vad")),
                                 parser.value(QStringLiteral("wav"))};
    for (const QString &out : outputs)
        if (!out.isEmpty())
            refuseOutputOntoInputs(out, {in});

    audio::AudioDecoder decoder(in, stream);
    const audio::AudioStreamInfo &info = decoder.info();
    const auto progress = [&](double seconds) {
        cli::reportProgress(qsizetype(seconds), qsizetype(std::max(info.duration, seconds)), Text::tr("seconds measured"));
        return true;
    };
    const audio::LoudnessFrames frames = audio::measureLoudness(decoder, progress);
    const audio::VoiceActivity vad = audio::voiceActivity(frames, vadOptions);
    const double offset = info.offsetToVideo;

    if (!outputs[0].isEmpty())
        writeFileAtomically(outputs[0], audio::loudnessCsv(frames, offset));
    if (!outputs[1].isEmpty())
        annotation::writeEaf(speechSet(in, audio::speechTier(vad, offset)), outputs[1]);
    if (!outputs[2].isEmpty()) {
        decoder.seek(0);
        audio::writeWav(decoder, outputs[2]);
    }

    QJsonArray intervals;
    for (const auto &[s, e] : vad.intervals)
        intervals.append(QJsonArray{s + offset, e + offset});
    const QJsonObject summary{{QStringLiteral("path"), in},
                              {QStringLiteral("stream"), info.index},
                              {QStringLiteral("codec"), info.codec},
                              {QStringLiteral("rate_hz"), info.sampleRate},
                              {QStringLiteral("channels"), info.channels},
                              {QStringLiteral("duration_s"), double(frames.samples) / info.sampleRate},
                              {QStringLiteral("offset_to_video_s"), offset},
                              {QStringLiteral("rms_dbfs"), frames.overallRmsDb},
                              {QStringLiteral("peak_dbfs"), frames.peakDb},
                              {QStringLiteral("integrated_lufs"), frames.integratedLufs},
                              {QStringLiteral("loudness_range_lu"), frames.loudnessRange},
                              {QStringLiteral("vad_onset_dbfs"), vad.onsetDb},
                              {QStringLiteral("vad_release_dbfs"), vad.releaseDb},
                              {QStringLiteral("speech_s"), vad.speechSeconds()},
                              {QStringLiteral("speech_rms_dbfs"), audio::meanSpeechDb(frames, vad)},
                              {QStringLiteral("speech_intervals"), intervals},
                              {QStringLiteral("damaged_packets"), decoder.damagedPackets()}};
    if (parser.isSet(QStringLiteral("json"))) {
        cli::printJson(QJsonDocument(summary));
        return cli::kExitOk;
    }
    cli::printLine(in);
    cli::printLine(Text::tr("  stream %1: %2, %3 Hz, %4 channels, %5 s, %6 ms after the video")
                       .arg(info.index).arg(info.codec).arg(info.sampleRate).arg(info.channels)
                       .arg(double(frames.samples) / info.sampleRate, 0, 'f', 3).arg(offset * 1000.0, 0, 'f', 1));
    cli::printLine(Text::tr("  level    RMS %1 dBFS, peak %2 dBFS").arg(frames.overallRmsDb, 0, 'f', 2).arg(frames.peakDb, 0, 'f', 2));
    cli::printLine(Text::tr("  R128     %1 LUFS integrated, range %2 LU").arg(frames.integratedLufs, 0, 'f', 2)
                       .arg(frames.loudnessRange, 0, 'f', 2));
    cli::printLine(Text::tr("  speech   %1 s in %2 intervals, %3 dBFS (onset %4, release %5 dBFS)")
                       .arg(vad.speechSeconds(), 0, 'f', 2).arg(vad.intervals.size())
                       .arg(audio::meanSpeechDb(frames, vad), 0, 'f', 2).arg(vad.onsetDb, 0, 'f', 1)
                       .arg(vad.releaseDb, 0, 'f', 1));
    if (decoder.damagedPackets() > 0)
        cli::printError(Text::tr("aubs audio: %1: %2 damaged packets skipped").arg(in).arg(decoder.damagedPackets()));
    return cli::kExitOk;
}

const aubs::cli::CommandRegistration reg("audio", QT_TRANSLATE_NOOP("aubs::cli::Commands", "speech loudness (RMS, EBU R128) and voice activity of a video's audio; decoded WAV"), &run);

}  // namespace
