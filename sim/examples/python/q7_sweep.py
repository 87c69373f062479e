#!/usr/bin/env python3
"""MRM along the self-motion of the Panda's posture q_min, from Python.

Loads the shipped Panda (with its hand), finds q_min's self-motion manifold (every posture
inside the joint limits with q_min's TCP position and flange orientation, parametrised by
q7: the C++ closed-form IK of src/robot/self_motion.h), evaluates the whole sweep with one
metrics_batch call and plots the MRM at the TCP against q7, with q_min marked.

    PYTHONPATH=build/python python3 sim/examples/python/q7_sweep.py --out q7_sweep.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import mrms


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="q7_sweep.png", help="PNG file to write")
    parser.add_argument("--samples", type=int, default=721, help="q7 grid over joint 7's range")
    args = parser.parse_args()

    robot = mrms.Robot.from_urdf()
    q_min = mrms.postures()["q_min"]
    sm = robot.self_motion(q_min, q7_samples=args.samples)
    batch = robot.metrics_batch(sm["q"], point="tcp")
    q7 = sm["q"][:, 6]

    fig, ax = plt.subplots(figsize=(7.5, 4.2), dpi=120)
    # one line per interval of q_min's own IK branch; other branches in grey
    for iv in sm["intervals"]:
        on = ((sm["branch"] == iv["branch"]) & (q7 >= iv["q7_lo_rad"]) & (q7 <= iv["q7_hi_rad"]))
        own = iv["branch"] == sm["branch_of_q"]
        ax.plot(q7[on], batch.mrm_kg[on], color="C0" if own else "0.75", lw=1.8 if own else 1.0,
                zorder=2 if own else 1)
    m = robot.metrics(q_min)
    ax.plot([q_min[6]], [m.mrm_kg], "o", color="C3", zorder=3, label=f"q_min: MRM {m.mrm_kg:.3f} kg")
    own = sm["branch"] == sm["branch_of_q"]
    k = np.argmin(np.where(own, batch.mrm_kg, np.inf))
    ax.plot([q7[k]], [batch.mrm_kg[k]], "v", color="C2", zorder=3,
            label=f"lowest on q_min's branch: {batch.mrm_kg[k]:.3f} kg at q7 = {q7[k]:.2f} rad")
    ax.plot([], [], color="0.75", label="other IK branches")
    ax.set_xlabel("q7 [rad]")
    ax.set_ylabel("MRM at the TCP [kg]")
    ax.set_title("Panda with hand: MRM along the self-motion of q_min")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"{len(q7)} postures on {len(sm['intervals'])} intervals; q_min on branch {sm['branch_of_q']}; "
          f"MRM {batch.mrm_kg[own].min():.3f}..{batch.mrm_kg[own].max():.3f} kg on it; wrote {args.out}")


if __name__ == "__main__":
    main()
