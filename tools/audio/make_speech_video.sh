#!/usr/bin/env bash
# Puts speech on a video: espeak-ng speaks sentences (as the paper's participants read them aloud),
# sox joins them with pauses and resamples to 48 kHz, ffmpeg muxes them as AAC into a copy of the
# video, starting OFFSET seconds after its first frame (the video stream is copied, not re-encoded).
#   tools/audio/make_speech_video.sh IN.mp4 OUT.mp4 [OFFSET=0.040]
# Used for the studio's screenshot in docs/audio.md; the tests make their own files.
set -euo pipefail
in="$1"; out="$2"; offset="${3:-0.040}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
sentences=("The quick brown fox jumps over the lazy dog."
           "Please read the next sentence aloud, at your normal volume."
           "Now a little louder: the rain in Spain stays mainly in the plain."
           "And quietly, as if someone were sleeping nearby.")
parts=()
for i in "${!sentences[@]}"; do
  espeak-ng -w "$work/s$i.wav" "${sentences[$i]}"
  sox "$work/s$i.wav" -r 48000 "$work/p$i.wav" pad 0.8 0.4
  parts+=("$work/p$i.wav")
done
sox "${parts[@]}" "$work/speech.wav"
ffmpeg -v error -y -i "$in" -itsoffset "$offset" -i "$work/speech.wav" -map 0:v -map 1:a -c:v copy -c:a aac "$out"
