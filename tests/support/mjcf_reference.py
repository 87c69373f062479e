#!/usr/bin/env python3
"""An independent second route to an MJCF arm's M(q), point Jacobian and MRM, for tests.

Written for the tests from MuJoCo's documented conventions (XML reference: default classes
and childclass, compiler angle and eulerseq, body/inertial/site orientations, hinge and
slide joints about their anchor by q - ref), with numpy only: no MuJoCo, no code of the
suite. What it reads: bodies, <inertial> (diaginertia or fullinertia), joints (hinge, slide),
sites, <default> classes of joints and sites. What it refuses (ValueError): inertia taken
from geoms on a moving body, free and ball joints, <frame>, <replicate>, <include>.

    python3 mjcf_reference.py FILE.xml --point BODY_OR_SITE[:x,y,z] --q v1,v2,... [--lock j=v,...]
        prints one JSON object: mrm_kg, principal_masses_kg, position_m, mass_matrix, jacobian_v

tests/sim/python/metrics_test.py compares Robot.from_mjcf with it (the Panda as `mrm --save-mjcf`
writes it, with and without a locked joint); it was also the check of the suite on the seven
MuJoCo Menagerie arms as published, which are not in the repository.
"""

import argparse
import json
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np


# ---- rotations (MuJoCo quaternions are w x y z) ----

def quat_to_mat(q):
    q = np.asarray(q, dtype=float)
    n = np.linalg.norm(q)
    if not n > 0:
        raise ValueError("zero quaternion")
    w, x, y, z = q / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def axis_angle_mat(axis, angle):
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def elementary(axis_char, angle):
    return axis_angle_mat({"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}[axis_char.lower()], angle)


class Compiler:
    def __init__(self, root):
        self.degree = True  # MuJoCo's default angle unit is the degree
        self.eulerseq = "xyz"
        for c in root.findall("compiler"):
            if "angle" in c.attrib:
                self.degree = c.attrib["angle"] == "degree"
            if "eulerseq" in c.attrib:
                self.eulerseq = c.attrib["eulerseq"]
            if c.attrib.get("inertiafromgeom") == "true":
                raise ValueError("inertiafromgeom=true: the reference reads explicit inertials only")
            if c.attrib.get("coordinate", "local") != "local":
                raise ValueError("coordinate=global is not read")

    def angle(self, x):
        return math.radians(x) if self.degree else x

    def orientation(self, a):
        """Rotation of an element's frame from its quat / axisangle / euler / xyaxes / zaxis."""
        if "quat" in a:
            return quat_to_mat(nums(a["quat"]))
        if "axisangle" in a:
            v = nums(a["axisangle"])
            return axis_angle_mat(v[:3], self.angle(v[3]))
        if "euler" in a:
            e = [self.angle(x) for x in nums(a["euler"])]
            R = np.eye(3)
            for ch, ang in zip(self.eulerseq, e):
                # lower case: axes rotate with the frame (intrinsic); upper case: fixed axes
                R = R @ elementary(ch, ang) if ch.islower() else elementary(ch, ang) @ R
            return R
        if "xyaxes" in a:
            v = nums(a["xyaxes"])
            x = np.array(v[:3]) / np.linalg.norm(v[:3])
            y = np.array(v[3:]) - np.dot(v[3:], x) * x
            y /= np.linalg.norm(y)
            return np.column_stack([x, y, np.cross(x, y)])
        if "zaxis" in a:
            z = np.array(nums(a["zaxis"]), dtype=float)
            z /= np.linalg.norm(z)
            # the minimal rotation taking (0, 0, 1) to z
            c = z[2]
            v = np.cross([0, 0, 1], z)
            s = np.linalg.norm(v)
            if s < 1e-15:
                return np.eye(3) if c > 0 else axis_angle_mat((1, 0, 0), math.pi)
            return axis_angle_mat(v / s, math.atan2(s, c))
        return np.eye(3)


def nums(text):
    return [float(t) for t in text.split()]


# ---- default classes ----

class Defaults:
    def __init__(self, root):
        self.classes = {}  # name -> (element, parent name)
        top = root.find("default")
        if top is not None:
            self._add(top, top.attrib.get("class", "main"), None)

    def _add(self, d, name, parent):
        self.classes[name] = (d, parent)
        for c in d.findall("default"):
            self._add(c, c.attrib["class"], name)

    def attrs(self, element, childclass):
        """The element's attributes over those its class gives (nested classes inherit)."""
        chain = []
        name = element.attrib.get("class", childclass)
        while name is not None and name in self.classes:
            chain.append(self.classes[name][0])
            name = self.classes[name][1]
        merged = {}
        for d in reversed(chain):
            for c in d.findall(element.tag):
                merged.update(c.attrib)
        merged.update(element.attrib)
        return merged


# ---- the tree ----

class Body:
    def __init__(self, name, parent, R, p):
        self.name, self.parent = name, parent
        self.R, self.p = R, p  # pose in the parent at the model's configuration
        self.joints = []       # dicts: type, axis (unit, body frame), pos, ref, armature, name
        self.mass = 0.0
        self.com = np.zeros(3)
        self.I = np.zeros((3, 3))  # about com, body axes
        self.sites = {}            # name -> (R, p) in the body frame


def read_model(path):
    root = ET.parse(path).getroot()
    if root.tag != "mujoco":
        raise ValueError("not MJCF")
    for bad in ("include",):
        if root.find(bad) is not None:
            raise ValueError("<%s> is not read" % bad)
    comp = Compiler(root)
    defaults = Defaults(root)
    bodies = []

    def walk(elem, parent, childclass):
        for c in elem:
            if c.tag in ("frame", "replicate", "attach", "composite", "flexcomp"):
                raise ValueError("<%s> is not read" % c.tag)
            if c.tag != "body":
                continue
            cc = c.attrib.get("childclass", childclass)
            b = Body(c.attrib.get("name", ""), parent, comp.orientation(c.attrib),
                     np.array(nums(c.attrib.get("pos", "0 0 0"))))
            bodies.append(b)
            for e in c:
                if e.tag == "freejoint":
                    raise ValueError("free joints are not read")
                if e.tag == "joint":
                    a = defaults.attrs(e, cc)
                    t = a.get("type", "hinge")
                    if t not in ("hinge", "slide"):
                        raise ValueError("joint type %s is not read" % t)
                    axis = np.array(nums(a.get("axis", "0 0 1")))
                    ref = float(a.get("ref", "0"))
                    b.joints.append({
                        "name": a["name"], "type": t, "axis": axis / np.linalg.norm(axis),
                        "pos": np.array(nums(a.get("pos", "0 0 0"))),
                        "ref": comp.angle(ref) if t == "hinge" else ref,
                        "armature": float(a.get("armature", "0")),
                        "range": nums(a["range"]) if "range" in a else None,
                    })
                elif e.tag == "inertial":
                    a = e.attrib
                    b.mass = float(a["mass"])
                    b.com = np.array(nums(a.get("pos", "0 0 0")))
                    if "fullinertia" in a:
                        f = nums(a["fullinertia"])
                        b.I = np.array([[f[0], f[3], f[4]], [f[3], f[1], f[5]], [f[4], f[5], f[2]]])
                    else:
                        Ri = comp.orientation(a)
                        b.I = Ri @ np.diag(nums(a["diaginertia"])) @ Ri.T
                elif e.tag == "site" and "name" in e.attrib:
                    a = defaults.attrs(e, cc)
                    b.sites[a["name"]] = (comp.orientation(a), np.array(nums(a.get("pos", "0 0 0"))))
            has_inertial = c.find("inertial") is not None
            moved = bool(b.joints) or (parent is not None and parent.moved)
            b.moved = moved
            if moved and not has_inertial and c.find("geom") is not None:
                raise ValueError("body %s: inertia from geoms is not read" % b.name)
            walk(c, b, cc)

    for wb in root.findall("worldbody"):
        walk(wb, None, "main")
    return bodies


# ---- kinematics and dynamics ----

def evaluate(bodies, q_free, locked):
    """World poses, and the columns (axis, anchor, kind) of every free dof, in tree order."""
    dofs = []       # (name, type, axis_W, anchor_W, armature)
    for b in bodies:
        dofs += [j for j in b.joints if j["name"] not in locked]
    names = [j["name"] for j in dofs]
    if len(q_free) != len(names):
        raise ValueError("expected %d joint values (%s)" % (len(names), ", ".join(names)))
    value = dict(zip(names, q_free))
    value.update(locked)
    pose = {}
    cols = []      # per dof: (type, axis_W, anchor_W)
    anc = {}       # body -> set of dof indices moving it
    index = {n: i for i, n in enumerate(names)}
    for b in bodies:
        if b.parent is None:
            R, p, moving = np.eye(3), np.zeros(3), set()
        else:
            R, p, moving = pose[b.parent.name][0], pose[b.parent.name][1], set(anc[b.parent.name])
        R = R @ b.R
        p = p + pose[b.parent.name][0] @ b.p if b.parent is not None else b.p.copy()
        for j in b.joints:
            axis_W = R @ j["axis"]
            anchor_W = p + R @ j["pos"]
            d = value[j["name"]] - j["ref"]
            if j["name"] in index:
                cols.append((index[j["name"]], j["type"], axis_W, anchor_W))
                moving.add(index[j["name"]])
            if j["type"] == "slide":
                p = p + axis_W * d
            else:
                Rj = axis_angle_mat(j["axis"], d)
                R = R @ Rj
                p = anchor_W - R @ j["pos"]
        pose[b.name] = (R, p)
        anc[b.name] = moving
    col_of = {i: (t, a, c) for i, t, a, c in cols}
    return names, dofs, pose, anc, col_of


def point_jacobian(n, dofs_moving, col_of, point_W):
    Jv, Jw = np.zeros((3, n)), np.zeros((3, n))
    for i in dofs_moving:
        t, a, c = col_of[i]
        if t == "slide":
            Jv[:, i] = a
        else:
            Jv[:, i] = np.cross(a, point_W - c)
            Jw[:, i] = a
    return Jv, Jw


def mass_matrix(bodies, names, dofs, pose, anc, col_of):
    n = len(names)
    M = np.zeros((n, n))
    for b in bodies:
        if b.mass == 0.0 and not b.I.any():
            continue
        R, p = pose[b.name]
        c_W = p + R @ b.com
        Jv, Jw = point_jacobian(n, anc[b.name], col_of, c_W)
        M += b.mass * Jv.T @ Jv + Jw.T @ (R @ b.I @ R.T) @ Jw
    for i, j in enumerate(dofs):
        M[i, i] += j["armature"]
    return M


def carlson_rf(x, y, z):
    """Carlson's R_F by the duplication theorem (Carlson 1995), to double precision."""
    for _ in range(1000):
        lam = math.sqrt(x * y) + math.sqrt(y * z) + math.sqrt(z * x)
        x, y, z = (x + lam) / 4, (y + lam) / 4, (z + lam) / 4
        a = (x + y + z) / 3
        if max(abs(a - x), abs(a - y), abs(a - z)) < 1e-4 * a:
            break
    X, Y = 1 - x / a, 1 - y / a
    Z = -X - Y
    E2, E3 = X * Y - Z * Z, X * Y * Z
    return (1 - E2 / 10 + E3 / 14 + E2 * E2 / 24 - 3 * E2 * E3 / 44) / math.sqrt(a)


def metrics(path, point, q, locked=None):
    locked = locked or {}
    bodies = read_model(path)
    names, dofs, pose, anc, col_of = evaluate(bodies, q, locked)
    link, _, offset = point.partition(":")
    off = np.array([float(v) for v in offset.split(",")]) if offset else np.zeros(3)
    body = next((b for b in bodies if b.name == link), None)
    if body is not None:
        R, p = pose[body.name]
        point_W = p + R @ off
    else:
        body = next((b for b in bodies if link in b.sites), None)
        if body is None:
            raise ValueError("no body or site %s" % link)
        R, p = pose[body.name]
        Rs, ps = body.sites[link]
        point_W = p + R @ (ps + Rs @ off)
    M = mass_matrix(bodies, names, dofs, pose, anc, col_of)
    Jv, _ = point_jacobian(len(names), anc[body.name], col_of, point_W)
    L = Jv @ np.linalg.solve(M, Jv.T)
    lam = np.linalg.eigvalsh(0.5 * (L + L.T))
    masses = sorted(1.0 / lam)
    mrm = math.sqrt(masses[0] * masses[1] * masses[2]) * carlson_rf(*masses)
    return {"mrm_kg": mrm, "principal_masses_kg": masses, "position_m": point_W.tolist(),
            "joints": names, "mass_matrix": M.tolist(), "jacobian_v": Jv.tolist()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--point", required=True)
    ap.add_argument("--q", required=True)
    ap.add_argument("--lock", default="")
    a = ap.parse_args()
    locked = {}
    for item in filter(None, a.lock.split(",")):
        k, v = item.split("=")
        locked[k] = float(v)
    q = [float(v) for v in a.q.split(",")]
    json.dump(metrics(a.file, a.point, q, locked), sys.stdout)
    print()


if __name__ == "__main__":
    main()
