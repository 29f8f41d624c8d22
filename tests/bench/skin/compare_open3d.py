#!/usr/bin/env python3
"""Open3D's ball pivoting on the same samples Nereid's skin uses.

    NEREID=build/h-skins/tests/bench/skin
    PROBE_XYZN=/tmp/octopus.xyzn $NEREID/skinprobe octopus        # prints Nereid's figures
    /usr/bin/python3 tests/bench/skin/compare_open3d.py /tmp/octopus.xyzn 84.787207

(or a document: `skinprobe resources/creatures/octopus.nereid`; compare_skins.sh runs all.)

Prints time (the first call, and the best of REPEATS calls in this process, as Nereid's side
gives its first build and the best of its warm ones), triangles, watertight / manifold /
self-intersecting and volume error.
"""
import sys
import time

import open3d as o3d


REPEATS = 3


def main():
    path, target = sys.argv[1], float(sys.argv[2])
    cloud = o3d.io.read_point_cloud(path, format="xyzn")
    distances = list(cloud.compute_nearest_neighbor_distance())
    spacing = sum(distances) / len(distances)
    for factors in ([1.3], [1.0, 1.3, 2.0, 4.0]):
        radii = o3d.utility.DoubleVector([f * spacing for f in factors])
        times = []
        for _ in range(REPEATS):
            start = time.perf_counter()
            mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(cloud, radii)
            times.append((time.perf_counter() - start) * 1000)
        watertight = mesh.is_watertight()
        volume = mesh.get_volume() if watertight else float("nan")
        print(
            f"open3d radii {factors} x {spacing:.4f}: {times[0]:.0f} ms first, "
            f"{min(times):.0f} ms best of {REPEATS}, {len(mesh.triangles)} triangles, "
            f"watertight {watertight}, edge-manifold {mesh.is_edge_manifold()}, "
            f"vertex-manifold {mesh.is_vertex_manifold()}, "
            f"self-intersecting {mesh.is_self_intersecting()}, "
            f"volume error {volume / target - 1 if watertight else 'n/a (not closed)'}"
        )


if __name__ == "__main__":
    main()
