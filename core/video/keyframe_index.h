#pragma once
// Where a video's keyframes are, from its container's packets without decoding a frame (OpenCV's
// raw stream mode, CAP_PROP_FORMAT = -1): about 3 ms per 10 s of 1080p H.264 here, 20 ms for a
// 26 Mbit/s stream. A seek has to decode from the keyframe before its target, so knowing where
// they are tells the decoder whether reading on or seeking reaches a frame sooner, and where the
// decoding after a seek really starts.
//
// A keyframe's number is its packet's place in decoding order. For the closed GOPs that cameras,
// phones and FFmpeg's x264 write, every frame decoded before a keyframe is also shown before it,
// so that is its frame number too. In open GOPs and variable-rate streams it can be a few frames
// off; the decoder uses the index to plan only and still checks every frame's timestamp.

#include <QString>
#include <atomic>
#include <vector>

namespace aubs {

// Ascending frame numbers of the keyframes; empty when the file cannot be read in raw mode (the
// decoder then plans without them). `cancel`, when given, stops the scan early (empty result).
std::vector<int> scanKeyframes(const QString &path, const std::atomic<bool> *cancel = nullptr);

}  // namespace aubs
