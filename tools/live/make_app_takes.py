#!/usr/bin/python3
"""Makes the small take folders in tests/data/live/takes/ in the Live Link Face app's own layout
(../shared/notes/formats.md, "Epic Live Link Face CSV"; docs/live.md): the first rows of the real
capture tests/data/real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv (MIT, its NOTICE.md), with
take.json as app 1.3.2 and 1.4.2 write it (no "fps": the rate is videoTargetFrameRate) and, for
1.4.2, a frame_log.csv whose host clock runs at the phone camera's 59.94 Hz, so a reader that uses
it gives times that differ measurably from the 60 fps timecode.

Run from the repository root: tools/live/make_app_takes.py
"""
import json
import os

ROWS = 40
SRC = "tests/data/real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"
OUT = "tests/data/live/takes"
START_NS = 559520374015734  # a host clock value as in the app's take.json
STEP_NS = 16683333           # 1 / 59.94 Hz


def main():
    with open(SRC, encoding="utf-8") as f:
        lines = f.read().splitlines()
    header, rows = lines[0], lines[1:1 + ROWS]
    tcs = [r.split(",", 1)[0] for r in rows]

    # 1.3.2: the header spelled BlendshapeCount, no frame log, fewer take.json fields.
    d = os.path.join(OUT, "app_1.3.2_MySlate_3")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "MySlate_3_iPhone.csv"), "w", encoding="utf-8", newline="\n") as f:
        f.write(header.replace("BlendShapeCount", "BlendshapeCount") + "\n" + "\n".join(rows) + "\n")
    with open(os.path.join(d, "take.json"), "w", encoding="utf-8") as f:
        json.dump({"version": 1, "appVersion": "v1.3.2 (build 112)", "slate": "MySlate", "take": 3,
                   "subject": "Jason_Millers_iPhone", "deviceModel": "iPhone12,1", "calibrated": False,
                   "videoTargetFrameRate": 60, "frames": ROWS - 1}, f, indent=2)

    # 1.4.2: take.json as in the note, frame_log.csv with B rows (and V rows between them).
    d = os.path.join(OUT, "app_1.4.2_MySlate_3")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "MySlate_3_iPhone.csv"), "w", encoding="utf-8", newline="\n") as f:
        f.write(header + "\n" + "\n".join(rows) + "\n")
    end_ns = START_NS + (ROWS - 1) * STEP_NS
    with open(os.path.join(d, "take.json"), "w", encoding="utf-8") as f:
        json.dump({"version": 1, "appVersion": "v1.4.2 (build 134)", "slate": "MySlate", "take": 3,
                   "identifier": "20231104_MySlate_3", "subject": "Jason_Millers_iPhone",
                   "deviceModel": "iPhone14,4", "date": "2023-11-04T00:32:09Z", "calibrated": False,
                   "videoTargetFrameRate": 60, "frames": ROWS, "startTimecode": tcs[0],
                   "endTimecode": tcs[-1],
                   "startTimestamp": {"value": START_NS, "timescale": 1000000000},
                   "endTimestamp": {"value": end_ns, "timescale": 1000000000}}, f, indent=2)
    with open(os.path.join(d, "frame_log.csv"), "w", encoding="utf-8", newline="\n") as f:
        f.write(f"A,0,{START_NS - 2000000},1000000000,{tcs[0]},0\n")
        for i, tc in enumerate(tcs):
            ns = START_NS + i * STEP_NS
            f.write(f"V,{i},{ns},1000000000,{tc},0\n")
            f.write(f"B,{i},{ns},1000000000,{tc},0\n")


if __name__ == "__main__":
    main()
