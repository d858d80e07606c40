#pragma once
// Writes what an AudioDecoder reads (from its position to the end) as a WAV file of 32-bit float
// samples at the stream's rate with its channels (WAVE_FORMAT_IEEE_FLOAT, which sox, ffmpeg and
// every editor read without conversion loss), streamed block by block through AtomicOutput: the
// target appears complete or not at all. A RIFF file holds at most 4 GiB: a longer stream is a
// FileError rather than a wrong header.

#include "core/audio/speech_measures.h"

#include <QByteArray>
#include <QString>

namespace aubs::audio {

class AudioDecoder;

// The 44- (16-bit PCM) or 58-byte (float, with its fact chunk) header of a canonical WAV file
// holding dataBytes of samples: the one WAV header writer (tests and benchmarks make their
// fixtures with it too, and may give sizes that lie, for bad-input tests).
enum class WavSamples { Pcm16, Float32 };
QByteArray wavHeader(int rate, int channels, quint64 dataBytes, WavSamples samples);

// Returns the sample frames written. Throws FileError; Cancelled when progress returns false.
qint64 writeWav(AudioDecoder &decoder, const QString &path, const Progress &progress = {});

}  // namespace aubs::audio
