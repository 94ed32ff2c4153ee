#!/usr/bin/env python3
"""How much of the back the person's own arm hides (issue 17 item 3, the partial view).

Compares a reference frame with the arms lowered against frames of the same body with the arms
swung; both must be generated with the same subject and camera, no noise, no breathing and no
sway (`bathbench generate ... --set noise.enabled=false --set breathing.amount=0
--set sway.amplitude_mm=0 --encoding binary`), so that a pixel changes only because the body
moved. A pixel counts as hidden when it is back skin (label 2) in the reference and, in the
swung frame, other body (label 3) nearer to the camera by more than MARGIN_MM (default 15):
the back's own motion moves its label's edge over the torso's side by a few millimetres of
depth (measured: almost all such pixels within +-15 mm), while the arm in front of the back is
nearer by centimetres. Pixels nearer by 5 to MARGIN_MM are printed apart as `ambiguous`.

    scripts/own_arm_share.py LOWERED.pcd SWUNG.pcd [SWUNG.pcd ...] [--margin-mm 15]

Reads the generator's organized binary PCD (datasets/FORMAT.md, Frames; `--encoding binary`).
Prints one line per swung frame. Python 3 standard library only.
"""
import argparse
import math
import struct
import sys

FIELDS = "x y z label face u v"


def fail(message):
    print(f"own_arm_share: {message}", file=sys.stderr)
    sys.exit(2)


def read_frame(path):
    """(width, height, labels, z) of an organized binary PCD with the generator's fields."""
    try:
        data = open(path, "rb").read()
    except OSError as e:
        fail(f"{path}: cannot read ({e.strerror})")
    marker = b"DATA binary\n"
    end = data.find(marker)
    if end < 0:
        fail(f"{path}: not a binary PCD (needs `generate --encoding binary`)")
    header = dict(line.split(" ", 1) for line in data[:end].decode("ascii", "replace").splitlines()
                  if line and not line.startswith("#") and " " in line)
    if header.get("FIELDS", "").strip() != FIELDS:
        fail(f"{path}: FIELDS is '{header.get('FIELDS', '').strip()}', expected '{FIELDS}'")
    width, height = int(header["WIDTH"]), int(header["HEIGHT"])
    record = struct.Struct("<fffIiff")
    body = data[end + len(marker):]
    if len(body) < width * height * record.size:
        fail(f"{path}: {len(body)} data bytes, expected {width * height * record.size}")
    labels, z = [], []
    for _, _, depth, label, _, _, _ in record.iter_unpack(body[:width * height * record.size]):
        labels.append(label)
        z.append(depth)
    return width, height, labels, z


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("lowered")
    parser.add_argument("swung", nargs="+")
    parser.add_argument("--margin-mm", type=float, default=15.0)
    args = parser.parse_args()
    width, height, ref_labels, ref_z = read_frame(args.lowered)
    back = sum(1 for label in ref_labels if label == 2)
    if back == 0:
        fail(f"{args.lowered}: no back pixels (label 2)")
    rows = []  # every frame is read and checked before anything is printed
    for path in args.swung:
        w, h, labels, z = read_frame(path)
        if (w, h) != (width, height):
            fail(f"{path}: {w}x{h}, the reference is {width}x{height}")
        hidden = ambiguous = 0
        for k in range(w * h):
            if ref_labels[k] != 2 or labels[k] != 3 or math.isnan(z[k]) or math.isnan(ref_z[k]):
                continue
            nearer_mm = (ref_z[k] - z[k]) * 1000.0
            if nearer_mm > args.margin_mm:
                hidden += 1
            elif nearer_mm > 5.0:
                ambiguous += 1
        rows.append((path, sum(1 for label in labels if label == 2), hidden, ambiguous))
    print(f"reference {args.lowered}: {back} back pixels")
    print("| frame | back pixels | hidden by the body (> margin) | share | ambiguous (5 mm - margin) |")
    print("|---|---:|---:|---:|---:|")
    for path, seen, hidden, ambiguous in rows:
        print(f"| {path} | {seen} | {hidden} | {100.0 * hidden / back:.2f} % | {ambiguous} |")


if __name__ == "__main__":
    main()
