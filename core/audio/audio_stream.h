#pragma once
// What the audio streams of a file are, read from the container by libavformat without decoding
// them: codec, rate, channels, duration and start time, and the start time of the file's first
// video stream, against which an audio stream's offset on the clock is measured (an mp4 whose
// audio starts 40 ms after its video has offsetToVideo = 0.040).

#include <QString>
#include <vector>

namespace aubs::audio {

struct AudioStreamInfo {
    int index = -1;           // the stream's index in the container
    QString codec;            // FFmpeg's codec name ("aac", "pcm_s16le", "opus", ...)
    QString codecLongName;
    bool decodable = false;   // this build has a decoder for the codec
    int sampleRate = 0;       // Hz
    int channels = 0;
    double startTime = 0.0;   // seconds on the container's clock (0 when the container gives none)
    double duration = 0.0;    // seconds (the container's estimate; the stream's or the file's)
    double offsetToVideo = 0.0;  // startTime minus the first video stream's start (0 without video)
    qint64 estimatedFrames() const { return qint64(duration * sampleRate + 0.5); }
};

struct AudioProbe {
    QString path;
    bool hasVideo = false;
    double videoStartTime = 0.0;
    std::vector<AudioStreamInfo> streams;  // every audio stream, in container order
    int bestStream = -1;                    // position in `streams` FFmpeg would pick, -1 when none
};

// Throws FileError when the file is absent or not a media file FFmpeg can open. A file without
// audio streams is not an error here (streams is empty); decoding it is (AudioDecoder).
AudioProbe probeAudio(const QString &path);

// Hard bounds on what a file may claim before anything is allocated from it.
constexpr int kMaxSampleRate = 768000;
constexpr int kMaxChannels = 64;

}  // namespace aubs::audio
