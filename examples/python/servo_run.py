#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Run vservo's closed loop from Python with each delay compensation and plot the true error
of every step (err_max_px of steps.csv) against time, one curve per --predict choice.

usage: servo_run.py [--marker color] [--motion smooth_fast] [--robot pa10] [--tau 0.003] [--out error.png]
"""

import argparse

import matplotlib
matplotlib.use("Agg")  # a file, not a window: runs anywhere, ctest included
import matplotlib.pyplot as plt  # noqa: E402

import vservo  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--marker", default="color", help="color, thinline, thickline, texture or apriltag")
    parser.add_argument("--motion", default="smooth_fast", help="a motion file or a shipped motion's name")
    parser.add_argument("--robot", default="pa10", help="pa10, free-camera, viper850 or afma6")
    parser.add_argument("--tau", default=0.003, type=float, help="detection delay in seconds (default 0.003)")
    parser.add_argument("--out", default="error.png", help="the plot (default: error.png)")
    args = parser.parse_args()

    plt.figure(figsize=(8, 4))
    for predict in ("none", "ff", "pose"):
        run = vservo.servo(marker=args.marker, motion=args.motion, robot=args.robot, dt=0.05, tau=args.tau,
                           predict=predict)
        s = run.summary
        print(f"predict {predict}: max error {s['max_err_px']:.3f} px, rms {s['rms_err_px']:.3f} px, "
              f"lost frames {s['lost_frames']}/{len(run.steps)}, {'tracked' if s['tracked'] else 'NOT TRACKED'}")
        plt.plot(run.steps["t"], run.steps["err_max_px"], label=f"predict {predict}")
    plt.xlabel("t (s)")
    plt.ylabel("err_max_px (px)")
    plt.yscale("log")
    plt.legend()
    plt.title(f"{args.marker} marker, {args.robot}, motion {args.motion}, dt 0.05 s, tau {args.tau * 1e3:g} ms")
    plt.savefig(args.out, dpi=80, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
