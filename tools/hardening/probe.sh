#!/bin/bash
# The hostile probe of issue 18 (docs/hardening.md, "The probe"): 40+ command lines a hostile but
# realistic user would try, each run once with its peak RSS (/usr/bin/time -v), its exit code,
# whether every input is byte-identical afterwards (SHA-256 of the input folder) and the first
# line of its stderr. Prints a Markdown table.
#   tools/hardening/probe.sh build/dev/studio/cli/aubs [BIG_PAIR_DIR]
# BIG_PAIR_DIR: a pair written by tools/hardening/make_big_pair.py (1M rows), for the memory rows.
set -u
AUBS=$(realpath "$1")
BIG=${2:-}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
W=$(mktemp -d /tmp/aubs-probe.XXXXXX)
trap 'umount "$W/small" 2>/dev/null; rm -rf "$W"' EXIT
IN=$W/in
mkdir -p "$IN"/{gt,pred,of,video,eaf} "$W/out"
cp "$SRC/tests/data/real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv" "$IN/gt/take.csv"
cp "$IN/gt/take.csv" "$IN/pred/_pred_take.csv"
cp "$SRC/tests/data/real/openface/OpenFace_Test.csv" "$IN/of/OpenFace_Test.csv"
cp "$IN/of/OpenFace_Test.csv" "$IN/of/_pred_OpenFace_Test.csv"
cp "$SRC/tests/data/real/video/single_face.mp4" "$IN/video/a.mp4"
cp "$IN/video/a.mp4" "$IN/video/b.mp4"
cp "$SRC/tests/data/annotation/elan_session.eaf" "$IN/eaf/session.eaf"
cp -r "$SRC/tests/data/align/pairs" "$IN/pairs"
OFPAIR=$(ls "$IN"/pairs/openface/*.csv | head -1)
printf 'jawOpen,eyeBlinkLeft\n0.5,1e39\n' > "$IN/big_cell.csv"
printf 'jawOpen,eyeBlinkLeft\n0.5,1e308\n' > "$IN/huge_cell.csv"
printf 'jawOpen,eyeBlinkLeft,jawOpen\n0.5,0.1,0.2\n' > "$IN/dup.csv"
/usr/bin/python3 - "$IN/shape.npy" <<'PY'
import struct, sys
h = b"{'descr': '<f4', 'fortran_order': False, 'shape': (9223372036854775807, 52), }"
h += b" " * (63 - (10 + len(h)) % 64) + b"\n"
open(sys.argv[1], "wb").write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(h)) + h + bytes(208))
PY
sed 's/TIME_VALUE="4250"/TIME_VALUE="999999999999999"/' "$IN/eaf/session.eaf" > "$IN/huge.eaf"
ffmpeg -v quiet -f lavfi -i testsrc=duration=2:size=160x120:rate=30 -c:v mpeg4 -movflags +faststart "$W/whole.mp4"
head -c $(( $(stat -c %s "$W/whole.mp4") / 2 )) "$W/whole.mp4" > "$IN/cut.mp4"
echo keep > "$W/out/readonly.csv"; chmod 0444 "$W/out/readonly.csv"
"$AUBS" metrics --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --bootstrap 0 --shard 1/2 --out "$W/out/part-1.json" > /dev/null 2>&1
digest() { (cd "$IN" && find . -type f -print0 | sort -z | xargs -0 sha256sum | sha256sum); }
BEFORE=$(digest)
echo "| # | case | exit | peak RSS MB | inputs intact | stderr (first line) |"
echo "|---:|---|---:|---:|---|---|"
N=0
probe() {  # probe NAME [--stdout FILE|--closed] -- ARGS...
    local name=$1 redirect=/dev/null; shift
    case "$1" in --stdout) redirect=$2; shift 2 ;; esac
    local closed=0; [ "$1" = --closed ] && { closed=1; shift; }
    [ "$1" = -- ] && shift
    N=$((N + 1))
    if [ $closed = 1 ]; then
        # time opens its -o file first: the shell closes stdout only for aubs itself
        /usr/bin/time -f %M -o "$W/rss" bash -c 'exec "$0" "$@" >&-' "$AUBS" "$@" 2> "$W/err"
    else
        /usr/bin/time -f %M -o "$W/rss" "$AUBS" "$@" > "$redirect" 2> "$W/err"
    fi
    local code=$?
    local rss=$(tail -1 "$W/rss"); local now=$(digest)
    local intact=yes; [ "$now" = "$BEFORE" ] || { intact=**NO**; BEFORE=$now; }
    local first=$(grep -v '^\[' "$W/err" | head -1 | sed "s|$W/||g; s/|/\\\\|/g" | cut -c1-150)
    printf '| %d | %s | %d | %d | %s | %s |\n' $N "$name" $code $(( rss / 1024 )) "$intact" "$first"
}
probe "convert IN IN" -- convert "$IN/gt/take.csv" "$IN/gt/take.csv"
probe "convert IN another/spelling/of/IN" -- convert "$IN/gt/take.csv" "$IN/gt/../gt/take.csv"
probe "convert IN /dev/full" -- convert "$IN/gt/take.csv" /dev/full
probe "convert IN a folder" -- convert "$IN/gt/take.csv" "$W/out"
probe "lag --out onto an OpenFace input" -- lag --openface-dir "$IN/pairs/openface" --arkit-dir "$IN/pairs/arkit" --out "$OFPAIR"
probe "lag --export-aligned into an input folder" -- lag --openface-dir "$IN/pairs/openface" --arkit-dir "$IN/pairs/arkit" --out "$W/out/lag.csv" --export-aligned "$IN/pairs"
probe "lag --out onto a character device (/dev/null)" -- lag --openface-dir "$IN/pairs/openface" --arkit-dir "$IN/pairs/arkit" --out /dev/null
probe "metrics --out onto the ground truth" -- metrics --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --out "$IN/gt/take.csv"
probe "report --out onto the ground truth" -- report --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --out "$IN/gt/take.csv"
probe "infer --out onto --openface" -- infer --model baseline --openface "$IN/of/OpenFace_Test.csv" --out "$IN/of/OpenFace_Test.csv"
probe "infer --out DIR = --openface DIR" -- infer --model baseline --openface "$IN/of" --out "$IN/of"
probe "compare-video --out onto an input video" -- compare-video "$IN/video/a.mp4" "$IN/video/b.mp4" --out "$IN/video/b.mp4"
probe "annotate export --out onto the .eaf" -- annotate export --eaf "$IN/eaf/session.eaf" --out "$IN/eaf/session.eaf"
probe "annotate auto --out onto its input" -- annotate auto --openface "$IN/of/OpenFace_Test.csv" --out "$IN/of/OpenFace_Test.csv"
probe "render --video V --out V" -- render --weights "$IN/gt/take.csv" --side-by-side "$IN/pred/_pred_take.csv" --video "$IN/video/a.mp4" --out "$IN/video/a.mp4"
probe "merge --out onto its shard" -- merge "$W/out/part-1.json" --out "$W/out/part-1.json"
probe "inspect > /dev/full" --stdout /dev/full -- inspect "$IN/gt/take.csv"
probe "inspect with stdout closed" --closed -- inspect "$IN/gt/take.csv"
probe "metrics --json > /dev/full" --stdout /dev/full -- metrics --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --json
probe "convert onto a read-only (0444) file" -- convert "$IN/gt/take.csv" "$W/out/readonly.csv"
probe "convert --force onto it (mode after: see below)" -- convert --force "$IN/gt/take.csv" "$W/out/readonly.csv"
MODE=$(stat -c %a "$W/out/readonly.csv")
mkdir -p "$W/small"
if mount -t tmpfs -o size=64k tmpfs "$W/small" 2>/dev/null; then
    probe "convert onto a 64 KiB tmpfs" -- convert "$IN/gt/take.csv" "$W/small/take.csv"
    head -c 1M /dev/zero > "$W/small/filler" 2>/dev/null  # fills it to the last byte
    probe "compare-video --out onto a full tmpfs" -- compare-video "$IN/video/a.mp4" "$IN/video/b.mp4" --max-frames 3 --out "$W/small/c.csv"
    LEFT=$(ls -A "$W/small" | grep -vc '^filler$')
fi
probe "metrics --bootstrap 1000000000" -- metrics --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --bootstrap 1000000000
probe "agree --rate 1e12" -- agree --eaf "$IN/eaf/session.eaf" --tier speech-A --tier2 speech-A --rate 1e12
probe ".eaf with TIME_VALUE 999999999999999" -- annotate info --eaf "$IN/huge.eaf"
probe "lag ncc-time --resample-hz 1e7" -- lag --method ncc-time --openface "$IN/of/OpenFace_Test.csv" --arkit "$IN/gt/take.csv" --resample-hz 1e7
probe "lag ncc-time --resample-hz 1000 (valid, long grid)" -- lag --method ncc-time --openface "$IN/of/OpenFace_Test.csv" --arkit "$IN/gt/take.csv" --resample-hz 1000
probe "render --set jawOpen=nan" -- render --set jawOpen=nan --out "$W/out/x.png"
probe "inspect --rate inf" -- inspect --rate inf "$IN/gt/take.csv"
probe "convert --rate 1e300" -- convert --rate 1e300 "$IN/gt/take.csv" "$W/out/x.csv"
probe "metrics --threshold nan" -- metrics --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --threshold nan
probe "metrics --time-range nan:inf" -- metrics --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --time-range nan:inf
probe "render --time -3" -- render --weights "$IN/gt/take.csv" --time -3 --out "$W/out/x.png"
probe "render --time 99999" -- render --weights "$IN/gt/take.csv" --time 99999 --out "$W/out/x.png"
probe "metrics with zero pairs" -- metrics --gt "$W/out" --pred "$IN/pred"
probe "a cell of 1e39" -- inspect "$IN/big_cell.csv"
probe "a cell of 1e308" -- inspect "$IN/huge_cell.csv"
probe "a duplicate header column" -- inspect "$IN/dup.csv"
probe "--pred GRU=" -- metrics --gt "$IN/gt" --pred GRU=
mkfifo "$W/fifo.csv"; (cat "$IN/gt/take.csv" > "$W/fifo.csv" &)
probe "a FIFO as input" -- inspect "$W/fifo.csv"
probe "a device as input (/dev/zero)" -- inspect --format plain /dev/zero
probe "a huge .npy shape" -- inspect "$IN/shape.npy"
probe "render --weights on an OpenFace CSV" -- render --weights "$IN/of/OpenFace_Test.csv" --time 1 --out "$W/out/x.png"
probe "report --shapes fooBar" -- report --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --shapes fooBar --out "$W/out/r.html"
probe "--gt given twice" -- metrics --gt "$IN/gt" --gt "$IN/pred" --pred "$IN/pred"
probe "merge of shard 1 of 2" -- merge "$W/out/part-1.json"
probe "an mp4 cut in half" -- inspect "$IN/cut.mp4"
probe "bare aubs" --
probe "report without XDG_RUNTIME_DIR" -- report --gt "$IN/gt/take.csv" --pred "$IN/pred/_pred_take.csv" --bootstrap 0 --out "$W/out/r.html"
if [ -n "$BIG" ]; then
    probe "metrics on a 1M-row pair" -- metrics --gt "$BIG/gt/big.csv" --pred "$BIG/pred/_pred_big.csv" --bootstrap 0
    probe "convert of a 1M-row track" -- convert --format plain "$BIG/gt/big.csv" "$W/out/big.csv"
fi
echo
echo "read-only file after --force: mode $MODE; files left on the tmpfs beside the filler: ${LEFT:-not mounted} (issue 18.4 left a 64 KiB fragment)"
