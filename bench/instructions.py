#!/usr/bin/env python3
"""Instructions per call of the library function a benchmark times, counted
by callgrind: deterministic where wall time on a shared machine is not, so
that a change to the code is compared by these counts, before and after.

    bench/instructions.py [build/bench/actpoly_bench]

Each case runs one benchmark under `valgrind --tool=callgrind` twice,
collecting only inside the named function: once for a single iteration
(the first calls, which allocate whatever workspace the benchmark reuses)
and once for many. The table gives the first run's instructions per call
and the steady state's: (many − few) / (their calls' difference), calls as
callgrind counted them.
"""
import os
import re
import subprocess
import sys
import tempfile

# (benchmark, function collected, --benchmark_min_time under valgrind)
CASES = [
    ("BM_HToV_LegCone/dd", "actpoly::ConversionBackend::ToVRepresentation(", "0.5"),
    ("BM_FWP/structured/hyq", "actpoly::ComputeFWP(", "0.5"),
    ("BM_FWP/structured/hyq_symmetric", "actpoly::ComputeFWP(", "0.5"),
    ("BM_FWP/structured/random", "actpoly::ComputeFWP(", "0.5"),
    ("BM_AWP/zonotope/hyq", "actpoly::ComputeAWP(", "0.5"),
    ("BM_ContainsBatch/indexed/1000", "actpoly::ContainmentIndex::ContainsBatch(", "0.5"),
    ("BM_ContainsLP/ours/random", "actpoly::LiftedLp::Contains(", "0.5"),
    ("BM_FeasibleRegion/preimage", "actpoly::RegionByPreimage(", "0.5"),
    ("BM_Trajectory/hyq/ik/ours", "actpoly::CheckTrajectory(", "0.5"),
]


def count(binary, benchmark, function, min_time):
    """The instructions inside `function`, and its calls."""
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
    print("| benchmark | function | first call | steady state (calls) |")
    print("|---|---|---:|---:|")
    for benchmark, function, min_time in CASES:
        few, few_calls = count(binary, benchmark, function, "1e-9")
        many, calls = count(binary, benchmark, function, min_time)
        if few_calls < 1 or calls <= few_calls:
            print(f"| `{benchmark}` | `{function.rstrip('(')}` | {few_calls} calls | {calls} calls |", flush=True)
            continue
        steady = (many - few) / (calls - few_calls)
        print(f"| `{benchmark}` | `{function.rstrip('(')}` | {few / few_calls / 1e6:.4g} M | {steady / 1e6:.4g} M "
              f"({calls}) |", flush=True)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/bench/actpoly_bench")
