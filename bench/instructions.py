#!/usr/bin/env python3
"""Instructions per call of the library function a benchmark times, counted
by callgrind: deterministic where wall time on a shared machine is not, so
that a change to the code is compared by these counts, before and after.

    bench/instructions.py [build/bench/actpoly_bench]

Each case runs one benchmark under `valgrind --tool=callgrind`, collecting
only inside the named function, and divides the instructions by the calls
callgrind counted. A benchmark that reuses a workspace runs a few
iterations, so its count is close to the steady state's.
"""
import os
import re
import subprocess
import sys
import tempfile

# (benchmark, function collected, --benchmark_min_time under valgrind)
CASES = [
    ("BM_FWP/structured/hyq", "actpoly::ComputeFWP(", "0.5"),
    ("BM_FWP/structured/hyq_symmetric", "actpoly::ComputeFWP(", "0.5"),
    ("BM_FWP/structured/random", "actpoly::ComputeFWP(", "0.5"),
    ("BM_AWP/zonotope/hyq", "actpoly::ComputeAWP(", "0.5"),
    ("BM_ContainsBatch/indexed/1000", "actpoly::ContainmentIndex::ContainsBatch(", "0.5"),
    ("BM_ContainsLP/ours/random", "actpoly::LiftedLp::Contains(", "0.5"),
    ("BM_FeasibleRegion/preimage", "actpoly::RegionByPreimage(", "0.5"),
]


def count(binary, benchmark, function, min_time):
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "callgrind.out")
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                        f"--toggle-collect={function}*", binary,
                        f"--benchmark_filter=^{re.escape(benchmark)}$",
                        f"--benchmark_min_time={min_time}"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        text = open(out).read()
    total = int(re.search(r"^totals: (\d+)", text, re.M).group(1))
    # A call arc is "cfn=(id) name" (the name only at its first use), then
    # "calls=N ...": sum the arcs into the collected function.
    ids = set(re.findall(r"^c?fn=\((\d+)\) " + re.escape(function), text, re.M))
    calls = sum(int(n) for callee, n in re.findall(r"^cfn=\((\d+)\).*\ncalls=(\d+)", text, re.M)
                if callee in ids)
    return total, calls


def main(binary):
    print("| benchmark | function | calls | instructions per call |")
    print("|---|---|---:|---:|")
    for benchmark, function, min_time in CASES:
        total, calls = count(binary, benchmark, function, min_time)
        per_call = f"{total / calls / 1e6:.2f} M" if calls else "no call"
        print(f"| `{benchmark}` | `{function.rstrip('(')}` | {calls} | {per_call} |", flush=True)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/bench/actpoly_bench")
