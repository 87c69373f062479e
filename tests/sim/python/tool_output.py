"""What the tests compare with: the C++ tools' own output (build/bin/mrm, build/bin/collide)."""

import json
import os
import subprocess

BIN_DIR = os.environ.get("MRMS_BIN_DIR", os.path.join(os.path.dirname(__file__), "../../../build/bin"))


def tool(name):
    return os.path.join(BIN_DIR, name)


def mrm_json(*args):
    """`mrm ARGS --json` parsed."""
    out = subprocess.run([tool("mrm"), *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def q_arg(q):
    """--q=... with every value exactly (repr of a float reads back to the same double)."""
    return "--q=" + ",".join(repr(float(x)) for x in q)


def random_postures(robot, n, seed):
    """n postures uniform inside the joint limits (fixed seed)."""
    import numpy as np

    rng = np.random.default_rng(seed)
    lim = robot.joint_limits
    return lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((n, robot.dof))
