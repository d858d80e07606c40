#pragma once
// Annotations as time windows: the sorted, disjoint [start, end) intervals where a tier (or
// some of its labels) holds, combined with include/exclude rules — e.g. metrics only where
// "speech", or everywhere except "tracking lost". Also the reverse: runs of frames where a
// per-sample condition holds, as intervals (used for automatic tiers and OpenFace AU events).

#include "core/annotation/annotation.h"
#include "core/model/track.h"

#include <QString>
#include <QStringList>
#include <cstdint>
#include <utility>
#include <vector>

namespace aubs::annotation {

// Sorted, non-overlapping, non-empty [start, end) pairs in seconds.
using IntervalList = std::vector<std::pair<double, double>>;

// Sorts, merges touching or overlapping intervals and drops empty ones.
IntervalList normalised(IntervalList list);
IntervalList unite(const IntervalList &a, const IntervalList &b);
IntervalList intersect(const IntervalList &a, const IntervalList &b);
IntervalList subtract(const IntervalList &a, const IntervalList &b);
double totalDuration(const IntervalList &list);

// A tier, or some labels of it.
struct LabelSelection {
    QString tier;
    QStringList labels;  // empty: every annotation of the tier
};
// Parses "tier" or "tier:label1,label2" (the CLI's --include/--exclude form).
LabelSelection parseSelection(const QString &text);

// The intervals of the selected annotations (points have no duration and add nothing).
// Throws std::invalid_argument when the tier does not exist.
IntervalList intervalsOf(const AnnotationSet &set, const LabelSelection &selection);

// (union of includes, or [spanStart, spanEnd) when there are none) within [spanStart, spanEnd),
// minus the union of excludes.
IntervalList evaluationWindows(const AnnotationSet &set, const std::vector<LabelSelection> &include,
                               const std::vector<LabelSelection> &exclude, double spanStart, double spanEnd);

// Runs of samples where mask[i] != 0, as [times[first], end) intervals: a run ends at the next
// sample's time, or one period after its last sample when that comes sooner (the last sample
// of a track, or a gap in the timestamps).
IntervalList runsToIntervals(const std::vector<double> &times, const std::vector<uint8_t> &mask, double period);

// A track's sample period: 1 / Track::frameRate() (nominal, else measured, else the fallback).
double samplePeriod(const Track &track);

// Per time, whether it lies in one of the intervals (t in [start, end)). times sorted.
std::vector<uint8_t> coverage(const std::vector<double> &times, const IntervalList &intervals);

}  // namespace aubs::annotation
