#!/usr/bin/python3
"""Turns a Live Link Face CSV into a raw capture of the app's network stream, as
`nc -ul 11111 > capture.udp` would have written it had the phone streamed that take (docs/live.md,
"Raw captures"): one full packet (version 6, big-endian) per CSV row, a header-only packet before
the first and then once a second, the frame time from the row's timecode at the take's rate, the
61 values reordered from the CSV's order to the packet's (Unreal's EARFaceBlendShape order).

  tools/live/make_capture.py IN.csv OUT.udp [--rows N] [--rate 60] [--subject NAME]

Rows with BlendShapeCount 0 (tracking lost) send nothing, as the phone sends no frame then.
tests/data/live/MySlate_3.udp is `--rows 180` of tests/data/real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv.
"""
import argparse
import csv
import struct

# The packet's order (Unreal's EARFaceBlendShape, Apple's documentation order) in CSV spelling.
PACKET_ORDER = """EyeBlinkLeft EyeLookDownLeft EyeLookInLeft EyeLookOutLeft EyeLookUpLeft EyeSquintLeft
EyeWideLeft EyeBlinkRight EyeLookDownRight EyeLookInRight EyeLookOutRight EyeLookUpRight EyeSquintRight
EyeWideRight JawForward JawLeft JawRight JawOpen MouthClose MouthFunnel MouthPucker MouthLeft MouthRight
MouthSmileLeft MouthSmileRight MouthFrownLeft MouthFrownRight MouthDimpleLeft MouthDimpleRight
MouthStretchLeft MouthStretchRight MouthRollLower MouthRollUpper MouthShrugLower MouthShrugUpper
MouthPressLeft MouthPressRight MouthLowerDownLeft MouthLowerDownRight MouthUpperUpLeft MouthUpperUpRight
BrowDownLeft BrowDownRight BrowInnerUp BrowOuterUpLeft BrowOuterUpRight CheekPuff CheekSquintLeft
CheekSquintRight NoseSneerLeft NoseSneerRight TongueOut HeadYaw HeadPitch HeadRoll LeftEyeYaw
LeftEyePitch LeftEyeRoll RightEyeYaw RightEyePitch RightEyeRoll""".split()
DEVICE_ID = "3B1F5E2C-7A4D-4E8B-9F60-2C1D0E3A4B5F"


def string(text):
    b = text.encode("utf-8")
    return struct.pack(">I", len(b)) + b


def header(subject, frame, subframe, rate):
    return b"\x06" + string(DEVICE_ID) + string(subject) + struct.pack(">ifii", frame, subframe, rate, 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("out")
    ap.add_argument("--rows", type=int, default=0)
    ap.add_argument("--rate", type=int, default=60)
    ap.add_argument("--subject", default="Jason_Millers_iPhone")
    a = ap.parse_args()
    with open(a.csv, encoding="utf-8") as f:
        rows = list(csv.reader(f))
    names = [n.strip() for n in rows[0]]
    lower = [n.lower() for n in names]
    count_col = lower.index("blendshapecount")
    cols = [names.index(n) for n in PACKET_ORDER]
    body = rows[1:1 + a.rows] if a.rows else rows[1:]
    out = bytearray()
    last_header_second = None
    for r in body:
        hh, mm, ss, ff = r[0].split(":")
        ff, sub = (ff.split(".") + ["0"])[:2]
        second = (int(hh) * 60 + int(mm)) * 60 + int(ss)
        frame = second * a.rate + int(ff)
        subframe = float("0." + sub)
        if last_header_second != second:
            out += header(a.subject, frame, subframe, a.rate)
            last_header_second = second
        if int(r[count_col]) == 0:
            continue
        out += header(a.subject, frame, subframe, a.rate) + bytes([61])
        out += b"".join(struct.pack(">f", float(r[c])) for c in cols)
    with open(a.out, "wb") as f:
        f.write(out)
    print(f"{a.out}: {len(body)} rows, {len(out)} bytes")


if __name__ == "__main__":
    main()
