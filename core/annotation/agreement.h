#pragma once
// Agreement between a FACS coding and OpenFace, or between two coders, per action unit.
//
// Frame-wise: both sides say present/absent on the same frames; from the 2x2 table
//   Cohen's kappa = (p_o - p_e) / (1 - p_e), p_o = (a + d) / n,
//   p_e = ((a + b)(a + c) + (c + d)(b + d)) / n^2   (a both present, b only the reference,
//   c only the other, d both absent), undefined (NaN) when p_e == 1;
// precision, recall and F1 take the reference (the coder, or the first coder) as truth.
// Event-level: events are the reference's annotations and the other side's (OpenFace: runs of
// present frames); they are matched one to one by greatest overlap (greedy), and the onset and
// offset errors of matched pairs are averaged (other minus reference, seconds).

#include "core/annotation/annotation.h"
#include "core/annotation/intervals.h"
#include "core/model/track.h"

#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

namespace aubs::annotation {

struct FrameAgreement {
    int bothPresent = 0, onlyReference = 0, onlyOther = 0, bothAbsent = 0;
    int frames() const { return bothPresent + onlyReference + onlyOther + bothAbsent; }
    double kappa() const;      // NaN when undefined
    double precision() const;  // NaN when the other side is never present
    double recall() const;     // NaN when the reference is never present
    double f1() const;         // NaN when both are undefined or zero
};
FrameAgreement frameAgreement(const std::vector<uint8_t> &reference, const std::vector<uint8_t> &other);

struct EventAgreement {
    int referenceEvents = 0, otherEvents = 0, matched = 0;
    double meanAbsOnsetError = 0, meanAbsOffsetError = 0;  // seconds; NaN when nothing matched
    double meanOnsetError = 0, meanOffsetError = 0;        // signed: > 0 the other side is late
};
EventAgreement eventAgreement(const IntervalList &reference, const IntervalList &other);

struct LabelAgreement {
    QString label;  // "AU12", or the label itself for non-FACS labels
    FrameAgreement frames;
    EventAgreement events;
};

struct AgreementReport {
    QString reference, other;  // what was compared, for printing
    int frames = 0;            // frames compared
    int excludedFrames = 0;    // OpenFace frames skipped because tracking failed
    std::vector<LabelAgreement> labels;
    QJsonObject toJson() const;
};

// Reads toJson()'s form back (`aubs agree --json` output, for reports): the 2x2 counts and the
// event figures, from which every score follows. Throws FileError naming path when the object
// is not such a report.
AgreementReport agreementFromJson(const QJsonObject &o, const QString &path);

struct OpenFaceAgreementOptions {
    // When set, OpenFace says "present" where AUxx_r >= threshold; otherwise where AUxx_c >= 0.5.
    std::optional<double> intensityThreshold;
};

// Frames are the OpenFace track's valid samples; a coded event covers the samples with
// onset <= t < offset. Compared AUs: those the track has a channel for (AUxx_c, or AUxx_r with
// a threshold). Labels are matched by AU number ("AU12", "12", "AU12C" are all AU 12).
// Throws std::invalid_argument when the track has none of the needed channels.
AgreementReport agreeWithOpenFace(const Tier &coding, const Track &openFace, const OpenFaceAgreementOptions &options = {});

// Frames at `rate` (frame i covers [i/rate, (i+1)/rate), judged at its centre) from the earliest
// start to the latest end of the two tiers. Compared labels: every label of either tier (AU
// labels folded by number). Throws std::invalid_argument for rate <= 0.
AgreementReport agreeBetweenCoders(const Tier &reference, const Tier &other, double rate);

}  // namespace aubs::annotation
