#!/usr/bin/env python3
"""Writes HyQ hopping in place, with a flight phase, as `actpoly trajectory` files.

    examples/trajectories/make_hop.py [hyq_hop.json] [--hover hyq_hover.json] [--acceleration 3] [--push 0.1] [--rate 400]

HyQ stands on its four feet (x ±0.35 m, y ±0.25 m, the ground 0.55 m below
the base, the CoM at the base origin) and pushes off: the CoM accelerates
upwards by A (`acceleration`) for T (`push`) seconds, leaving the ground at
v = A T; in flight no foot is down and the CoM falls freely, a = g⃗, for
2v/g seconds, landing with −v; the landing, decelerating by A for T
seconds, brings it back to rest where it started. Every sample gives its
`com_acceleration` and the base's velocity exactly, so no finite
difference straddles touchdown or lift-off. The flight samples are
feasible exactly: the CoM's motion needs no force.

`--hover` also writes the same schedule with the CoM held still in the air
instead of falling: with no foot down nothing can hold it, so those samples
are infeasible, and the reason says what the motion would need.
"""
import argparse
import json

FEET = {"LF": (0.35, 0.25), "RF": (0.35, -0.25), "LH": (-0.35, 0.25), "RH": (-0.35, -0.25)}
GROUND = -0.55  # m, the ground's height in the world; the base starts at 0
G = 9.81  # m/s²


def hop(A, T, rate, hover):
    v = A * T
    flight = 2.0 * v / G
    phases = [(T, "push"), (flight, "flight"), (T, "land")]
    samples, start = [], 0.0
    z0, zdot0 = 0.0, 0.0  # the CoM at the start of each phase
    for duration, name in phases:
        a = {"push": A, "flight": -G, "land": A}[name]
        if hover and name == "flight":
            a = 0.0
        steps = max(2, int(round(duration * rate)))
        last = name == "land"
        for i in range(steps + (1 if last else 0)):
            tau = i * duration / steps
            z, zdot = z0 + zdot0 * tau + 0.5 * a * tau * tau, zdot0 + a * tau
            if hover and name == "flight":
                z, zdot = z0, 0.0
            z, zdot = round(z, 12), round(zdot, 12)
            sample = {"t": round(start + tau, 9), "com": [0.0, 0.0, z], "com_acceleration": [0.0, 0.0, a],
                      "base_position": [0.0, 0.0, z], "base_velocity": [0.0, 0.0, zdot], "feet": {}}
            if name != "flight":
                sample["feet"] = {leg: [x, y, GROUND] for leg, (x, y) in FEET.items()}
            samples.append(sample)
        if not (hover and name == "flight"):
            z0, zdot0 = z0 + zdot0 * duration + 0.5 * a * duration * duration, zdot0 + a * duration
        else:
            zdot0 = -v  # lands as the hop would have
        start += duration
    return samples


def write(path, samples):
    header = {"robot": "hyq", "mass": 85.0, "friction": {"mu": 0.8}}
    with open(path, "w") as out:  # a sample per line
        out.write(json.dumps(header)[:-1] + ',\n "samples": [\n')
        out.write(",\n".join("  " + json.dumps(s) for s in samples))
        out.write("\n ]}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", default="hyq_hop.json")
    parser.add_argument("--hover", help="also write the hovering variant here")
    parser.add_argument("--acceleration", type=float, default=3.0, help="push-off acceleration, m/s²")
    parser.add_argument("--push", type=float, default=0.1, help="push-off (and landing) duration, s")
    parser.add_argument("--rate", type=float, default=400.0, help="samples per second")
    args = parser.parse_args()
    write(args.output, hop(args.acceleration, args.push, args.rate, hover=False))
    if args.hover:
        write(args.hover, hop(args.acceleration, args.push, args.rate, hover=True))


if __name__ == "__main__":
    main()
