#pragma once
// A Track is the one data model every reader produces and every view, metric and model consumes:
// N named channels x T samples of float32, with a timestamp in seconds for every sample, the
// nominal rate the source claims, and a per-sample validity mask.
//
// Values are stored channel-major (each channel contiguous) because curves, metrics and
// filters walk one channel at a time; a frame across channels is a strided row.
//
// Invalid samples are kept, never dropped or zero-filled: a sample whose source said
// "tracking lost" keeps whatever values the file had (OpenFace writes zeros there), and a
// missing cell is NaN. Consumers decide how to treat them (skip, interpolate, mask a metric).

#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <vector>

namespace aubs {

// Where a track came from, shown in inspectors and carried into report provenance.
struct SourceInfo {
    QString path;     // file it was read from (empty for computed tracks)
    QString format;   // format id, see io/format.h (e.g. "openface", "livelinkface")
    QString notes;    // human-readable facts found while reading (inferred rate, header variant)
    QString licence;  // when known (bundled and test data)
};

// The frame rate assumed when nothing says otherwise (a track of fewer than two samples without
// a declared rate, an empty session): 60 Hz, the rate of the paper's ARKit captures and of plain
// blend-shape files without a time column.
inline constexpr double kFallbackFrameRateHz = 60.0;

// What a track's channels mean; decides the default axis, colours and which computations apply.
enum class TrackKind {
    ActionUnits,  // OpenFace output: AUxx_r intensities (0-5), AUxx_c presence, pose, gaze
    BlendShapes,  // ARKit blend-shape weights (0-1), optionally with head/eye rotations
    Other,
};

using ChannelMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;

class Track {
public:
    Track() = default;
    // values is samples x channels; timestamps has one entry per sample, non-decreasing.
    Track(QStringList channelNames, ChannelMatrix values, std::vector<double> timestamps,
          double nominalRateHz, TrackKind kind = TrackKind::Other);

    int channelCount() const { return int(m_names.size()); }
    int sampleCount() const { return int(m_values.rows()); }
    bool isEmpty() const { return m_values.rows() == 0; }

    const QStringList &channelNames() const { return m_names; }
    // Index of a channel by its exact name, or -1.
    int channelIndex(const QString &name) const;

    const ChannelMatrix &values() const { return m_values; }
    ChannelMatrix &values() { return m_values; }
    float value(int sample, int channel) const { return m_values(sample, channel); }
    // Channel c as a contiguous column of sampleCount() floats.
    const float *channelData(int c) const { return m_values.col(c).data(); }

    const std::vector<double> &timestamps() const { return m_timestamps; }
    double timeAt(int sample) const { return m_timestamps[size_t(sample)]; }
    double startTime() const { return isEmpty() ? 0.0 : m_timestamps.front(); }
    double endTime() const { return isEmpty() ? 0.0 : m_timestamps.back(); }
    // Span covered, counting the last sample's own period: T / rate for a regular track.
    double duration() const;

    // The rate the source declares (or the one inferred when it declares none).
    double nominalRate() const { return m_nominalRate; }
    void setNominalRate(double hz) { m_nominalRate = hz; }
    // (T - 1) / (t_last - t_first): the paper's "average frame rate"; 0 for fewer than 2 samples.
    double measuredRate() const;
    // The rate frames are stepped, drawn and windowed at: nominal, else measured, else
    // kFallbackFrameRateHz. The one frame-rate fallback of aubs.
    double frameRate() const;

    // Index of the last sample whose timestamp is <= t (clamped to [0, T-1]); -1 when empty.
    int sampleAtOrBefore(double t) const;
    // Index of the sample whose timestamp is nearest to t; -1 when empty.
    int nearestSample(double t) const;

    const std::vector<uint8_t> &validity() const { return m_valid; }
    bool isValid(int sample) const { return m_valid[size_t(sample)] != 0; }
    void setValid(int sample, bool valid) { m_valid[size_t(sample)] = valid ? 1 : 0; }
    int invalidCount() const;
    // Maximal runs of invalid samples as [first, last] index pairs.
    std::vector<std::pair<int, int>> invalidSpans() const;

    TrackKind kind() const { return m_kind; }
    void setKind(TrackKind kind) { m_kind = kind; }
    const SourceInfo &source() const { return m_source; }
    SourceInfo &source() { return m_source; }
    void setSource(SourceInfo s) { m_source = std::move(s); }

    // A new track holding only the listed channels, in that order (names must exist).
    Track selectChannels(const QStringList &names) const;

private:
    QStringList m_names;
    ChannelMatrix m_values;
    std::vector<double> m_timestamps;
    std::vector<uint8_t> m_valid;
    double m_nominalRate = 0.0;
    TrackKind m_kind = TrackKind::Other;
    SourceInfo m_source;
};

// Timestamps t_i = i / rate for a regular track.
std::vector<double> regularTimestamps(int samples, double rateHz, double start = 0.0);

}  // namespace aubs
