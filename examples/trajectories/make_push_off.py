#!/usr/bin/env python3
"""Writes a Solo-12-like push-off as an `actpoly trajectory` file.

    examples/trajectories/make_push_off.py [solo_push_off.json] [--acceleration 16] [--duration 0.15] [--rate 200]

The robot (robots/solo12_like.urdf, 2.57 kg) crouches on its four feet,
fixed at x ±0.19 m, y ±0.15 m, its base (the CoM at the base origin) 0.18 m
above them, and pushes off: from rest the CoM accelerates upwards by
a(t) = A sin(πt/T) (A = `acceleration`, T = `duration`, given exactly as
`com_acceleration`), rising A T²/π and leaving at 2AT/π — the moment the
feet would leave the ground. Its motors follow a torque–speed line
(`torque_speed`: 3.6 N·m at stall, none left at 12 rad/s, at most the
URDF's 2.7 N·m), so the knees lose torque as they extend fast.
"""
import argparse
import json
import math

FEET = {"FL": (0.19, 0.15), "FR": (0.19, -0.15), "HL": (-0.19, 0.15), "HR": (-0.19, -0.15)}
START_HEIGHT = 0.18  # m, base above the feet


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default="solo_push_off.json")
    parser.add_argument("--acceleration", type=float, default=16.0, help="peak CoM acceleration, m/s²")
    parser.add_argument("--duration", type=float, default=0.15, help="s")
    parser.add_argument("--rate", type=float, default=200.0, help="samples per second")
    args = parser.parse_args()

    A, T = args.acceleration, args.duration
    samples = []
    count = int(round(T * args.rate))
    for i in range(count + 1):
        t = i * T / count
        height = START_HEIGHT + A * T / math.pi * (t - T / math.pi * math.sin(math.pi * t / T))
        acceleration = A * math.sin(math.pi * t / T)
        com = [0.0, 0.0, height]
        samples.append({"t": round(t, 9), "com": com, "com_acceleration": [0.0, 0.0, acceleration],
                        "base_position": com, "feet": {leg: [x, y, 0.0] for leg, (x, y) in FEET.items()}})

    header = {"robot": {"urdf": "../../robots/solo12_like.urdf", "base": "base_link",
                        "feet": {"FL": "FL_FOOT", "FR": "FR_FOOT", "HL": "HL_FOOT", "HR": "HR_FOOT"}},
              "mass": 2.57, "friction": {"mu": 0.6},
              "torque_speed": {"stall_torque": 3.6, "no_load_speed": 12.0, "peak_torque": 2.7}}
    with open(args.output, "w") as out:  # a sample per line
        out.write(json.dumps(header)[:-1] + ',\n "samples": [\n')
        out.write(",\n".join("  " + json.dumps(s) for s in samples))
        out.write("\n ]}\n")


if __name__ == "__main__":
    main()
