#!/usr/bin/env python3
"""Blender's Skin modifier on a Nereid creature, for the side-by-side skin comparison.

The balls come from our own tools (no kinematics here): `nereid-cli pose FILE` gives every
ball's centre and radius; the document gives the parents, of which the first (primary) ones
become the edges of the skeleton, as a Blender user would draw it. Skin radii are the ball
radii; the Skin modifier is followed by a Subdivision Surface modifier (levels 0..2 measured).

    CLI=build/h-skins/app/cli/nereid-cli
    $CLI pose resources/creatures/octopus.nereid > /tmp/octopus-pose.json
    blender -b --factory-startup --python tests/bench/skin/compare_blender.py -- \
        /tmp/octopus-pose.json resources/creatures/octopus.nereid

Prints, per subdivision level, the evaluation time (median of several evaluations), the
triangle count, whether the result is a closed oriented 2-manifold without self-intersections,
and the volume error against the target sum of 4/3 pi r^3.
"""
import json
import math
import statistics
import sys
import time

import bmesh
import bpy
from mathutils.bvhtree import BVHTree


def load(pose_path, document_path):
    with open(pose_path) as f:
        pose = json.load(f)
    with open(document_path) as f:
        document = json.load(f)
    index = {b["id"]: i for i, b in enumerate(pose["balls"])}
    centres = [tuple(b["center"]) for b in pose["balls"]]
    radii = [b["radius"] for b in pose["balls"]]
    edges, roots = [], []
    for b in document["balls"]:
        parents = b.get("parents", [])
        if parents:
            edges.append((index[parents[0]], index[b["id"]]))
        else:
            roots.append(index[b["id"]])
    return centres, radii, edges, roots


def build_object(centres, radii, edges, roots, levels):
    mesh = bpy.data.meshes.new("skeleton")
    mesh.from_pydata(centres, edges, [])
    obj = bpy.data.objects.new("creature", mesh)
    bpy.context.scene.collection.objects.link(obj)
    skin = obj.modifiers.new("skin", "SKIN")
    skin.use_smooth_shade = True
    layer = mesh.skin_vertices[""].data if "" in mesh.skin_vertices else mesh.skin_vertices[0].data
    for i, r in enumerate(radii):
        layer[i].radius = (r, r)
        layer[i].use_root = i in roots
    if levels > 0:
        sub = obj.modifiers.new("subdivision", "SUBSURF")
        sub.levels = levels
        sub.render_levels = levels
    return obj


def evaluate(obj, repeats):
    times = []
    result = None
    for _ in range(repeats):
        obj.data.update()  # invalidate the evaluated mesh so the modifiers run again
        start = time.perf_counter()
        depsgraph = bpy.context.evaluated_depsgraph_get()
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        times.append((time.perf_counter() - start) * 1000)
        if result is None:
            result = bmesh.new()
            result.from_mesh(mesh)
        evaluated.to_mesh_clear()
    return statistics.median(times), result


def verdict(bm):
    bmesh.ops.triangulate(bm, faces=bm.faces[:])
    triangles = len(bm.faces)
    manifold = all(e.is_manifold and e.is_contiguous for e in bm.edges) and all(
        v.is_manifold for v in bm.verts
    )
    bm.faces.ensure_lookup_table()
    tree = BVHTree.FromBMesh(bm, epsilon=0.0)
    crossings = len(tree.overlap(tree))  # pairs of faces sharing no vertex that intersect
    volume = bm.calc_volume(signed=True)
    return triangles, manifold, crossings, volume


def main():
    argv = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else []
    if len(argv) < 2:
        sys.exit("usage: blender -b --python compare_blender.py -- POSE.json DOCUMENT.nereid")
    centres, radii, edges, roots = load(argv[0], argv[1])
    target = sum(4.0 / 3.0 * math.pi * r**3 for r in radii)
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for levels in (0, 1, 2):
        obj = build_object(centres, radii, edges, roots, levels)
        ms, bm = evaluate(obj, 7)
        triangles, manifold, crossings, volume = verdict(bm)
        bm.free()
        watertight = manifold and crossings == 0 and volume > 0
        print(
            f"blender skin+subsurf {levels}: {ms:.1f} ms, {triangles} triangles, "
            f"watertight {watertight} (closed manifold {manifold}, {crossings} crossing face "
            f"pairs), volume {volume:.4f} target {target:.4f} error {volume / target - 1:+.4f}",
            flush=True,
        )
        bpy.data.objects.remove(obj)


if __name__ == "__main__":
    main()
