#!/usr/bin/env python3
"""Turns actpoly_bench JSON (run with --benchmark_repetitions) into the
markdown tables of docs/benchmarks.md: one table per case, one row per
backend, the median time, its ratio to dd, and the correctness counter.

    build/bench/actpoly_bench --benchmark_repetitions=5 \\
        --benchmark_enable_random_interleaving=true \\
        --benchmark_report_aggregates_only=true --benchmark_format=json > bench.json
    bench/report.py bench.json
"""
import json
import sys
from collections import OrderedDict

UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def pretty(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def main(path):
    data = json.load(open(path))
    cases = OrderedDict()
    for run in data["benchmarks"]:
        if run.get("aggregate_name", "median") != "median":
            continue
        name = run.get("run_name", run["name"]).replace("/iterations:1", "")
        case, backend = name.rsplit("/", 1)
        seconds = run["real_time"] * UNITS[run["time_unit"]]
        cases.setdefault(case, {})[backend] = (seconds, run)
    context = data["context"]
    print(f"Machine: {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz, "
          f"load average {', '.join(f'{x:.2f}' for x in context.get('load_avg', []))}; "
          f"{context['date']}.\n")
    for case, backends in sorted(cases.items()):
        baseline = backends.get("dd", (None,))[0]
        print(f"### {case}\n")
        print("| backend | median | time / dd time | vertices | facets | correct | exact fallback |")
        print("| --- | ---: | ---: | ---: | ---: | :---: | :---: |")
        for backend, (seconds, run) in sorted(backends.items(), key=lambda item: item[1][0]):
            ratio = f"{seconds / baseline:.1f}×" if baseline else "—"
            print(f"| {backend} | {pretty(seconds)} | {ratio} | {int(run.get('vertices', 0))} | "
                  f"{int(run.get('facets', 0))} | {'yes' if run.get('correct') == 1 else '**no**'} | "
                  f"{'yes' if run.get('exact_fallback') == 1 else 'no'} |")
        print()


if __name__ == "__main__":
    main(sys.argv[1])
