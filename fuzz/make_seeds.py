#!/usr/bin/env python3
"""Writes the small hand-made seeds of fuzz/corpus/ (PCD and PLY in every encoding, a sequence
manifest for fuzz_sequence's folder, ROS 2 depth Image messages); the scenario and suite seeds are copies of the project's
own files. Deterministic: rerunning rewrites the same bytes. Run from the repository root."""
import json
import math
import os
import shutil
import struct

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus")


def lzf(data):
    """Greedy LZF (the format of datasets/io/lzf.hpp): literal runs and back references."""
    out, lit, i, last = bytearray(), bytearray(), 0, {}
    def flush():
        nonlocal lit
        while lit:
            run, lit = lit[:32], lit[32:]
            out.append(len(run) - 1)
            out.extend(run)
    while i < len(data):
        key = bytes(data[i:i + 3])
        ref = last.get(key)
        last[key] = i
        if len(key) == 3 and ref is not None and i - ref <= 8192:
            n = 3
            while n < 264 and i + n < len(data) and data[ref + n] == data[i + n]:
                n += 1
            flush()
            off, code = i - ref - 1, n - 2
            if code < 7:
                out += bytes([(code << 5) | (off >> 8), off & 0xFF])
            else:
                out += bytes([(7 << 5) | (off >> 8), code - 7, off & 0xFF])
            i += n
        else:
            lit.append(data[i])
            i += 1
    flush()
    return bytes(out)


def points(n, truth):
    pts = []
    for i in range(n):
        p = [0.01 * i, -0.02 * i, 0.8 + 0.001 * i] if i % 5 != 3 else [math.nan] * 3
        if truth:
            p += [i % 4, -1 if i % 3 == 0 else i, 0.25, 0.5]
        pts.append(p)
    return pts


def pcd(encoding, w, h, truth=True):
    pts = points(w * h, truth)
    names = "x y z label face u v" if truth else "x y z"
    types = "F F F U I F F" if truth else "F F F"
    k = len(names.split())
    head = ("# .PCD v0.7\nVERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT %d\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n"
            % (names, " ".join(["4"] * k), types, " ".join(["1"] * k), w, h, w * h, encoding))
    fmt = "fffIiff" if truth else "fff"
    if encoding == "ascii":
        body = "".join(" ".join(str(v) for v in p) + "\n" for p in pts).encode()
    elif encoding == "binary":
        body = b"".join(struct.pack("<" + fmt, *p) for p in pts)
    else:  # column after column, then LZF
        raw = b"".join(struct.pack("<" + fmt[c] * len(pts), *[p[c] for p in pts]) for c in range(k))
        packed = lzf(raw)
        body = struct.pack("<II", len(packed), len(raw)) + packed
    return head.encode() + body


def pcd_mixed():
    """Padding, COUNT > 1, 1-8 byte integers and doubles, an extra field."""
    head = ("VERSION 0.7\nFIELDS x _ y z rgb label\nSIZE 8 1 4 2 4 1\nTYPE F U F I F U\n"
            "COUNT 1 3 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary\n").encode()
    body = b"".join(struct.pack("<d3Bfhfb", 0.5 * i, 1, 2, 3, 1.5, i, 0.0, i) for i in range(3))
    return head + body


def ply_cloud(fmt, truth):
    pts = points(6, truth)
    props = ["float x", "float y", "float z"] + (
        ["uint label", "int face", "float u", "float v"] if truth else [])
    head = "ply\nformat %s 1.0\ncomment seed\nobj_info num_cols 3\nobj_info num_rows 2\n" % fmt
    head += "element vertex 6\n" + "".join("property %s\n" % p for p in props) + "end_header\n"
    if fmt == "ascii":
        body = "".join(" ".join(str(v) for v in p) + "\n" for p in pts).encode()
    else:
        e = "<" if fmt == "binary_little_endian" else ">"
        body = b"".join(struct.pack(e + ("fffIiff" if truth else "fff"), *p) for p in pts)
    return head.encode() + body


def ply_big_endian_doubles():
    head = ("ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
            "property uchar intensity\nproperty double y\nproperty double z\n"
            "property list uchar short extra\nend_header\n").encode()
    body = b"".join(struct.pack(">dBddBhh", i, 7, -i, 1.0 + i, 2, 5, 6) for i in range(3))
    return head + body


def ply_mesh(fmt):
    verts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 1)]
    faces = [(0, 1, 2, 3), (0, 1, 4), (1, 2, 4)]
    head = ("ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
            "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
            % (fmt, len(verts), len(faces)))
    if fmt == "ascii":
        body = "".join("%g %g %g\n" % v for v in verts)
        body += "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces) + "0 1\n"
        return (head + body).encode()
    body = b"".join(struct.pack("<fff", *v) for v in verts)
    body += b"".join(struct.pack("<B%di" % len(f), len(f), *f) for f in faces)
    return head.encode() + body + struct.pack("<ii", 0, 1)


def sequence_manifest(frames, background):
    """Names the 2 x 2 frame and background that fuzz_sequence puts beside sequence.json."""
    m = {"format": "bathbench.sequence/1", "name": "seed", "posture": "tilt", "fps": 15.0,
         "camera": {"width": 2, "height": 2, "fx": 421.0, "fy": 421.0, "cx": 1.0, "cy": 1.0,
                    "model": "d455"},
         "T_chair_camera": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
         "frames": [{"index": i, "t": i / 15.0, "cloud": "frames/000000.pcd"}
                    for i in range(frames)],
         "generator": {"subject": "s1", "seed": 7, "motion": {"joint": "lateral_bend"}}}
    if background:
        m["background"] = "background.pcd"
    return (json.dumps(m, indent=2) + "\n").encode()


def ros2_image(encoding, big):
    """A sensor_msgs/msg/Image as CDR (XCDR1; each primitive aligned to its size from the
    header's end): 64 x 48 of depth 0.5-1.3 m with a hole, the camera of fuzz_ros2_image."""
    order, px = (">" if big else "<"), (4 if encoding == "32FC1" else 2)
    out = bytearray([0, 0 if big else 1, 0, 0])
    def put(fmt, v):
        size = struct.calcsize(fmt)
        while (len(out) - 4) % size:
            out.append(0)
        out.extend(struct.pack(order + fmt, v))
    def string(text):
        put("I", len(text) + 1)
        out.extend(text.encode() + b"\0")
    put("i", 1700000000)
    put("I", 5000)
    string("camera_depth_optical_frame")
    put("I", 48)
    put("I", 64)
    string(encoding)
    out.append(1 if big else 0)
    put("I", 64 * px)
    pixels = bytearray()
    for v in range(48):
        for u in range(64):
            z = 0.0 if (u < 4 and v < 4) else 0.5 + 0.8 * (u + v) / 110.0
            pixels.extend(struct.pack(order + "f", z) if px == 4 else
                          struct.pack(order + "H", round(z / 0.001)))
    put("I", len(pixels))
    out.extend(pixels)
    return bytes(out)


def write(target, name, data):
    os.makedirs(os.path.join(CORPUS, target), exist_ok=True)
    with open(os.path.join(CORPUS, target, name), "wb") as f:
        f.write(data)


def main():
    for enc in ("ascii", "binary", "binary_compressed"):
        write("pcd", "organized_%s.pcd" % enc, pcd(enc, 4, 3))
        write("pcd", "xyz_%s.pcd" % enc, pcd(enc, 10, 1, truth=False))
    write("pcd", "empty.pcd", pcd("binary", 0, 1, truth=False))
    write("pcd", "mixed_types.pcd", pcd_mixed())
    write("ply", "cloud_ascii.ply", ply_cloud("ascii", True))
    write("ply", "cloud_le.ply", ply_cloud("binary_little_endian", True))
    write("ply", "cloud_be.ply", ply_cloud("binary_big_endian", False))
    write("ply", "doubles_be.ply", ply_big_endian_doubles())
    write("ply", "mesh_ascii.ply", ply_mesh("ascii"))
    write("ply", "mesh_le.ply", ply_mesh("binary_little_endian"))
    write("sequence", "one_frame.json", sequence_manifest(1, False))
    write("sequence", "three_frames_background.json", sequence_manifest(3, True))
    write("ros2_image", "depth_16uc1_le.cdr", ros2_image("16UC1", False))
    write("ros2_image", "depth_32fc1_be.cdr", ros2_image("32FC1", True))
    for target, folder in (("scenario", "scenarios/postures"), ("scenario", "tests/sequence/data"),
                           ("suite", "scenarios/suites")):
        for name in sorted(os.listdir(os.path.join(ROOT, folder))):
            os.makedirs(os.path.join(CORPUS, target), exist_ok=True)
            shutil.copyfile(os.path.join(ROOT, folder, name), os.path.join(CORPUS, target, name))


if __name__ == "__main__":
    main()
