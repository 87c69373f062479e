"""mrms: reflected-mass safety metrics of robot arms, and the Table I collision replay.

The metrics core of the C++ suite (the same functions `mrm` and `collide` call), over
NumPy arrays. SI units throughout (m, kg, s, N, rad). Start with::

    import mrms
    robot = mrms.Robot.from_urdf()            # the shipped Panda with its hand
    m = robot.metrics(mrms.postures()["q_min"], point="tcp")
    m.mrm_kg, m.principal_masses_kg, m.status

Errors: ValueError for bad input (the message names what was wrong), OSError for files
that cannot be read, mrms.MujocoError when MuJoCo reports an error.
"""

import os as _os


def _find_shipped_data():
    """The folder with the shipped models/ and experiments/ (share/mrm_suite), found from
    this package's place: build/python/mrms in the build tree, PREFIX/lib/python3.X/
    dist-packages/mrms when installed. MRMS_DATA_DIR, when set, wins (as for the tools)."""
    if _os.environ.get("MRMS_DATA_DIR"):
        return
    here = _os.path.dirname(_os.path.abspath(__file__))
    for up in (2, 4):
        candidate = _os.path.normpath(_os.path.join(here, *([".."] * up), "share", "mrm_suite"))
        if all(_os.path.isdir(_os.path.join(candidate, d)) for d in ("models", "experiments")):
            _os.environ["MRMS_DATA_DIR"] = candidate
            return


_find_shipped_data()

from mrms._core import (
    STATUS_NAMES,
    Metrics,
    MetricsBatch,
    MujocoError,
    Robot,
    mrm_from_masses,
    plan_motion,
    postures,
    replay,
    transient_speed_limit,
)
from mrms import iso15066

__all__ = [
    "STATUS_NAMES",
    "Metrics",
    "MetricsBatch",
    "MujocoError",
    "Robot",
    "iso15066",
    "mrm_from_masses",
    "plan_motion",
    "postures",
    "replay",
    "transient_speed_limit",
]
