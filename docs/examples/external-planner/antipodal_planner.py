#!/usr/bin/env python3
"""An example grasp planner for gaze.grasp.external (protocol gaze.grasp-external/1,
docs/grasp-external.md). Standard library only.

Reads one request from stdin, looks for pairs of cloud points whose normals roughly oppose each
other along the line between them (antipodal pairs), and answers a few ranked two-finger grasps on
stdout: a pre-grasp waypoint 10 cm back along the approach and the grasp waypoint, the thumb and the
index fingertips (the distal links of the hand description) at the two points. Deterministic for a
seed. A demonstration of the protocol, not a good grasp planner: see README.md.
"""

import json
import math
import random
import sys

PROTOCOL = "gaze.grasp-external/1"
SAMPLE = 250                  # cloud points considered (a seeded random subset)
MIN_WIDTH, MAX_WIDTH = 0.01, 0.11  # metres between the two contacts
MAX_ANGLE = math.radians(35)  # normals' deviation from the line between the points
REACH = 0.12                  # wrist to the contact midpoint along the approach, metres
BACK_OFF = 0.10               # the pre-grasp waypoint this far back along the approach
MIN_SEPARATION = 0.01         # grasps whose contact midpoints are closer count as one
MAX_ANSWERS = 8


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def add(a, b, s=1.0):
    return [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return [a[0] / n, a[1] / n, a[2] / n] if n > 1e-12 else None


def quaternion(x, y, z):
    """xyzw of the rotation whose columns are the unit axes x, y, z (right-handed)."""
    m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2])
        q = [0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s, (m[1][0] - m[0][1]) / s]
    n = math.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


class Hand:
    """The joint vector and the fingertip links of a gaze.hand/1 description."""

    def __init__(self, description, joint_count):
        links = description["links"]
        # The joint vector: revolute joints without a coupling, in link order (hand-and-swept-volume.md).
        self.joints = [link["joint"] for link in links
                       if link.get("joint", {}).get("type") == "revolute" and "coupling" not in link["joint"]]
        if len(self.joints) != joint_count:
            raise ValueError("the hand description has %d actuated joints, hand_info says %d"
                             % (len(self.joints), joint_count))
        names = [link["name"] for link in links]
        distal = [i for i, name in enumerate(names) if name.endswith("distal")]
        self.thumb = names.index("thumb_distal") if "thumb_distal" in names else (distal[0] if distal else 0)
        self.index = names.index("index_distal") if "index_distal" in names else (distal[-1] if distal else 0)

    def configuration(self, flexion):
        """Abductions at 0, every other joint at `flexion` of its range (clamped to the limits)."""
        values = []
        for joint in self.joints:
            lo, hi = joint["limits"]["lower"], joint["limits"]["upper"]
            target = 0.0 if "abduction" in joint.get("name", "") else lo + flexion * (hi - lo)
            values.append(min(hi, max(lo, target)))
        return values


def antipodal_pairs(points, normals, rng):
    usable = [i for i in range(len(points)) if normals[i] is not None and None not in normals[i]]
    chosen = sorted(rng.sample(usable, min(SAMPLE, len(usable))))
    cos_max = math.cos(MAX_ANGLE)
    pairs = []
    for a in range(len(chosen)):
        i = chosen[a]
        for b in range(a + 1, len(chosen)):
            j = chosen[b]
            line = sub(points[j], points[i])
            width = norm(line)
            if not MIN_WIDTH <= width <= MAX_WIDTH:
                continue
            axis = [c / width for c in line]
            # Normals are taken as unoriented (Γ's are oriented toward one sensor, which may face
            # the far side): each must lie along the line between the points, either way.
            ci, cj = abs(dot(normals[i], axis)), abs(dot(normals[j], axis))
            if ci < cos_max or cj < cos_max:
                continue
            score = math.log(ci) + math.log(cj) - 2.0 * abs(width - 0.06)
            pairs.append((score, i, j))
    pairs.sort(key=lambda p: (-p[0], p[1], p[2]))
    return pairs


def grasp_for(pi, pj, ni, nj, score, sensor_origin, hand):
    centre = [(pi[k] + pj[k]) / 2 for k in range(3)]
    axis = unit(sub(pj, pi))
    # Contact normals point toward the finger: out of the object, away from the other contact.
    ni = unit(ni) if dot(ni, axis) < 0 else unit([-c for c in ni])
    nj = unit(nj) if dot(nj, axis) > 0 else unit([-c for c in nj])
    if abs(axis[2]) < 0.5:
        grasp_type = "top-pinch"
        x = unit([axis[0], axis[1], 0.0])
        z = [0.0, 0.0, -1.0]        # approach straight down
    else:
        grasp_type = "side-pinch"
        x = axis
        toward = sub(centre, sensor_origin)
        z = unit(add(toward, x, -dot(toward, x))) or unit(cross(x, [1.0, 0.0, 0.0])) or [0.0, 1.0, 0.0]
    y = cross(z, x)
    orientation = quaternion(x, y, z)
    wrist = add(centre, z, -REACH)
    pre = add(wrist, z, -BACK_OFF)
    return {
        "grasp_type": grasp_type,
        "trajectory": [
            {"wrist": {"position": pre, "orientation": orientation}, "joints": hand.configuration(0.0)},
            {"wrist": {"position": wrist, "orientation": orientation}, "joints": hand.configuration(0.4)},
        ],
        "squeeze_joints": hand.configuration(0.6),
        "log_likelihood": score,
        "quality": None,
        "clearance": None,
        "contacts": [
            {"position": pi, "normal": ni, "link": hand.thumb, "weight": 0.5},
            {"position": pj, "normal": nj, "link": hand.index, "weight": 0.5},
        ],
        "link_normals": [[-c for c in ni], [-c for c in nj]],
    }


def plan(request):
    if request.get("protocol") != PROTOCOL:
        raise ValueError("expected protocol %s, got %r" % (PROTOCOL, request.get("protocol")))
    cloud = request["cloud"]
    if cloud["normals"] is None:
        raise ValueError("this planner needs the cloud's normals")
    hand = Hand(request["hand"], request["hand_info"]["joint_count"])
    rng = random.Random(request["seed"])
    points, normals = cloud["points"], cloud["normals"]
    wanted = min(MAX_ANSWERS, request["max_grasps"])
    grasps, centres = [], []
    for score, i, j in antipodal_pairs(points, normals, rng):
        if len(grasps) >= wanted:
            break
        centre = [(points[i][k] + points[j][k]) / 2 for k in range(3)]
        if any(norm(sub(centre, c)) < MIN_SEPARATION for c in centres):
            continue
        centres.append(centre)
        grasps.append(grasp_for(points[i], points[j], normals[i], normals[j], score,
                                cloud["sensor_origin"], hand))
    return grasps


def main():
    request = json.load(sys.stdin)
    try:
        answer = {"protocol": PROTOCOL, "grasps": plan(request)}
    except (KeyError, TypeError, ValueError) as e:
        answer = {"protocol": PROTOCOL, "error": "antipodal_planner: %s: %s" % (type(e).__name__, e)}
    json.dump(answer, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
