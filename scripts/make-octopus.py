#!/usr/bin/env python3
"""Writes resources/creatures/octopus.nereid: a mantle of three balls and eight tapering arms of
twelve balls each, curling gently down and out. Directions are chosen in world space and turned
into the Ball1 angles of the spec (R = R_P·Ry(theta1)·Rz(theta2), child along R·e_x)."""
import json, math, sys

def ry(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]

def rz(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]

def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]

def col(m, j):
    return [m[i][j] for i in range(3)]

def angles_for(parent_axes, direction):
    n = math.sqrt(sum(d * d for d in direction))
    local = [sum(parent_axes[k][i] * direction[k] for k in range(3)) / n for i in range(3)]
    theta2 = math.asin(max(-1.0, min(1.0, local[1])))
    theta1 = math.atan2(-local[2], local[0])
    return theta1, theta2

balls = []
next_id = 0
def add(parents, radius, name=None, **dofs):
    global next_id
    ball = {"id": next_id}
    if name:
        ball["name"] = name
    if parents:
        ball["parents"] = parents
    ball["radius"] = radius
    ball.update(dofs)
    balls.append(ball)
    next_id += 1
    return ball["id"]

identity = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
head_r = 1.6
head = add([], head_r, "head", translation=[0, 0, 0], rotation=[1, 0, 0, 0])
# The mantle rises above the head along +z: theta1 = -90 turns x onto z.
mantle = add([head], 1.9, "mantle", theta1=-90, theta2=0)
add([mantle], 1.35, "mantle tip", theta1=0, theta2=0)

def rounded(v):
    return round(v, 4)

arm_balls = 12
for arm in range(8):
    azimuth = math.radians(45 * arm + 22.5)
    elevation = math.radians(-32)
    direction = [math.cos(elevation) * math.cos(azimuth), math.cos(elevation) * math.sin(azimuth),
                 math.sin(elevation)]
    parent, parent_axes, parent_r = head, identity, head_r
    radius = 0.55
    for k in range(arm_balls):
        t1, t2 = angles_for(parent_axes, direction)
        t1, t2 = rounded(math.degrees(t1)), rounded(math.degrees(t2))
        name = "arm %d" % (arm + 1) if k == 0 else None
        ball = add([parent], rounded(radius), name, theta1=t1, theta2=t2)
        axes = mul(parent_axes, mul(ry(math.radians(t1)), rz(math.radians(t2))))
        parent, parent_axes, parent_r = ball, axes, radius
        # Curl: first downwards, then the tips sweep outwards and a little up.
        x = col(axes, 0)
        outward = [math.cos(azimuth), math.sin(azimuth), 0]
        bend = -0.16 if k < 5 else 0.14
        pull = [0, 0, -1] if k < 5 else outward
        direction = [x[i] + (abs(bend)) * pull[i] for i in range(3)]
        radius *= 0.86

document = {
    "format": "nereid", "version": 1, "name": "octopus", "fps": 24, "frames": [0, 48],
    "balls": balls, "skin": {"preserve_volume": True},
}
out = sys.argv[1] if len(sys.argv) > 1 else "resources/creatures/octopus.nereid"
with open(out, "w") as f:
    f.write(json.dumps(document, indent=1) + "\n")
print("wrote %s: %d balls" % (out, len(balls)))
