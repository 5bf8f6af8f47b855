#!/usr/bin/env python3
"""Writes a HyQ trot as an `actpoly trajectory` file, from a gait description.

    examples/trajectories/make_trot.py [hyq_trot.json] [--speed 0.5] [--duration 2] [--phase 0.25] [--rate 100]

The gait: the diagonals LF+RH and RF+LH alternate, each on the ground for
one phase (0.25 s, a 2 Hz stride), the four feet down together at the
instant the support changes. The base moves forward at `speed`, its CoM at
the base origin, 0.55 m above the ground; each stance foot lands where the
nominal stance (x ±0.35 m, y ±0.25 m) puts it at the middle of its phase.

Two feet can push only along forces whose line meets the line through
them: with no angular-momentum rate, the ZMP (linear inverted pendulum,
ω² = g / z) must lie on the support diagonal. Forward speed is constant, so
the ZMP's x is the CoM's; the CoM's lateral sway y(τ) solves
y − ÿ/ω² = k v τ (the diagonal's y, k its slope, τ the time from the middle
of the phase) with ẏ = 0 where the support changes:

    y(τ) = k v (τ − sinh(ωτ) / (ω cosh(ωT/2)))

— a sway of about 4 mm at 0.5 m/s, continuous with its speed from phase to
phase since k changes sign with the diagonal. The file gives the CoM's
acceleration exactly (`com_acceleration`), so no finite difference blurs
the ZMP off the diagonal.
"""
import argparse
import json
import math

HALF_LENGTH, HALF_WIDTH, HEIGHT, GRAVITY = 0.35, 0.25, 0.55, 9.81
# Each diagonal: its legs with their nominal (x, y) signs.
DIAGONALS = [{"LF": (1, 1), "RH": (-1, -1)}, {"RF": (1, -1), "LH": (-1, 1)}]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default="hyq_trot.json")
    parser.add_argument("--speed", type=float, default=0.5, help="forward speed, m/s")
    parser.add_argument("--duration", type=float, default=2.0, help="s")
    parser.add_argument("--phase", type=float, default=0.25, help="one diagonal's stance, s")
    parser.add_argument("--rate", type=float, default=100.0, help="samples per second")
    args = parser.parse_args()

    v, T = args.speed, args.phase
    omega = math.sqrt(GRAVITY / HEIGHT)
    slopes = [HALF_WIDTH / HALF_LENGTH, -HALF_WIDTH / HALF_LENGTH]  # LF–RH rises with x, RF–LH falls

    def feet(phase):
        middle = (phase + 0.5) * T
        return {leg: [v * middle + sx * HALF_LENGTH, sy * HALF_WIDTH, -HEIGHT]
                for leg, (sx, sy) in DIAGONALS[phase % 2].items()}

    samples = []
    count = int(round(args.duration * args.rate))
    for i in range(count + 1):
        t = i / args.rate
        phase = min(int(math.floor(t / T + 1e-9)), int(round(args.duration / T)) - 1)
        tau = t - (phase + 0.5) * T
        k = slopes[phase % 2]
        y = k * v * (tau - math.sinh(omega * tau) / (omega * math.cosh(omega * T / 2)))
        y_dd = -k * v * omega * math.sinh(omega * tau) / math.cosh(omega * T / 2)
        com = [v * t, y, 0.0]
        down = feet(phase)
        on_boundary = abs(t / T - round(t / T)) < 1e-9
        if on_boundary and 0 < round(t / T) < round(args.duration / T):
            down.update(feet(phase - 1))  # the support changes: all four feet down
        samples.append({"t": round(t, 9), "com": com, "com_acceleration": [0.0, y_dd, 0.0],
                        "base_position": com, "feet": down})

    with open(args.output, "w") as out:  # a sample per line
        out.write('{"robot": "hyq", "mass": 85.0, "friction": {"mu": 0.8},\n "samples": [\n')
        out.write(",\n".join("  " + json.dumps(s) for s in samples))
        out.write("\n ]}\n")


if __name__ == "__main__":
    main()
