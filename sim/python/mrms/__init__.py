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

from mrms._core import (
    STATUS_NAMES,
    Metrics,
    MetricsBatch,
    MujocoError,
    Robot,
    mrm_from_masses,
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
    "postures",
    "replay",
    "transient_speed_limit",
]
