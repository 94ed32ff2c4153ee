#!/usr/bin/env python3
"""Point-to-plane ICP with Open3D as a bathbench `exec` backend (issue 18 item 3).

bathbench runs   p2plane_icp.py [options] SOURCE.pcd TARGET.pcd INIT.txt OUT.json
and reads OUT.json: {"T_target_source": [16 numbers, row-major], "status": "ok" | why not,
"stages_s": {...}, "fitness_m": ..., "iterations": ...}. The same steps as the built-in
o3d_p2plane backend: voxel grid on both clouds, target normals oriented toward the sensor,
point-to-plane ICP from the initial guess.
"""
import argparse
import json
import math
import sys
import time

T_START = time.perf_counter()
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

IMPORT_S = time.perf_counter() - T_START


def read_init(path):
    values = [float(v) for v in open(path).read().split()]
    if len(values) != 16:
        raise ValueError(f"{path}: expected 16 numbers, found {len(values)}")
    return np.array(values).reshape(4, 4)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxel", type=float, default=0.005, help="voxel edge [m]")
    parser.add_argument("--normal-radius", type=float, default=0.02, help="[m]")
    parser.add_argument("--normal-max-nn", type=int, default=30)
    parser.add_argument("--max-correspondence", type=float, default=0.02, help="[m]")
    parser.add_argument("--max-iterations", type=int, default=50)
    parser.add_argument("--relative-rmse", type=float, default=1e-9)
    parser.add_argument("--min-overlap", type=float, default=0.3,
                        help="share of source inliers below which the status is not ok")
    parser.add_argument("source")
    parser.add_argument("target")
    parser.add_argument("init")
    parser.add_argument("out")
    a = parser.parse_args()

    t = time.perf_counter()
    source = o3d.io.read_point_cloud(a.source)
    target = o3d.io.read_point_cloud(a.target)
    init = read_init(a.init)
    read_s = time.perf_counter() - t
    if len(source.points) == 0 or len(target.points) == 0:
        raise ValueError("a cloud has no points")

    t = time.perf_counter()
    src = source.voxel_down_sample(a.voxel)
    tgt = target.voxel_down_sample(a.voxel)
    downsample_s = time.perf_counter() - t

    t = time.perf_counter()
    tgt.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(a.normal_radius, a.normal_max_nn))
    tgt.orient_normals_towards_camera_location(np.zeros(3))  # the camera sits at the origin
    normals_s = time.perf_counter() - t

    t = time.perf_counter()
    reg = o3d.pipelines.registration
    icp = reg.registration_icp(
        src, tgt, a.max_correspondence, init, reg.TransformationEstimationPointToPlane(),
        reg.ICPConvergenceCriteria(a.relative_rmse, a.relative_rmse, a.max_iterations))
    fine_s = time.perf_counter() - t

    ok = icp.fitness >= a.min_overlap
    answer = {
        "T_target_source": [float(v) for v in np.asarray(icp.transformation).reshape(-1)],
        "status": "ok" if ok else f"overlap {icp.fitness:.3f} below {a.min_overlap}",
        "fitness_m": float(icp.inlier_rmse) if math.isfinite(icp.inlier_rmse) else None,
        # The import and file reading are this script's overhead: reported, not a stage
        # bathbench knows, so they land in other_s.
        "stages_s": {"downsample": downsample_s, "normals": normals_s, "fine": fine_s,
                     "python_import": IMPORT_S, "read": read_s},
    }
    with open(a.out, "w") as out:
        json.dump(answer, out)


if __name__ == "__main__":
    try:
        main()
    except Exception as e:  # a clear message on stderr and exit 1: bathbench shows the tail
        print(f"p2plane_icp.py: {e}", file=sys.stderr)
        sys.exit(1)
