#!/usr/bin/python3
"""Turns actpoly_bench JSON (run with --benchmark_repetitions) into the
markdown tables of docs/benchmarks.md, and draws the backend comparison.

    bench/report.py [--figure docs/benchmarks.png] run.json [more.json ...]

Conversions (BM_HToV_*, BM_VToH_*): one table per case, one row per
backend, the median time, its ratio to dd and the correctness counters.
Wrench families (BM_FWP, BM_AWP, BM_ContainsLP, ...): one table per family,
one row per benchmark, the median CPU time (wall-clock for the threaded
batches) and, where the family has a baseline run in the same JSON (qhull's
generic hull, GLPK, every row, the projection, one thread), how many times
faster than it. Only medians are read.
"""
import argparse
import json
from collections import OrderedDict

UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}

# Per wrench family: the baseline's name part, which replaces ours at the
# same position of the benchmark's name.
BASELINES = OrderedDict([
    ("BM_FWP", ("structured", "generic_qhull")),
    ("BM_AWP", ("zonotope", "generic_qhull")),
    ("BM_ContainsLP", ("ours", "glpk")),
    ("BM_ContainsHRep", ("indexed", "plain")),
    ("BM_ContainsBatch", ("indexed", "plain")),
    ("BM_FeasibleRegion", ("preimage", "projection")),
    ("BM_CWC", ("dd", "cdd")),
    ("BM_Trajectory", ("ours", "glpk")),
    ("BM_StanceBatch", ("2", "1")),
    ("BM_TrajectoryBatch", ("2", "1")),
])
# Families that run on several threads: their wall-clock time, not the
# calling thread's CPU time (the baseline is the same work on one thread).
WALL_CLOCK = {"BM_StanceBatch", "BM_TrajectoryBatch"}


def pretty(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def medians(paths):
    """The median run of each benchmark (a later file's replaces an earlier
    one's), and each file's context with the families it gave."""
    runs, contexts = OrderedDict(), []
    for path in paths:
        data = json.load(open(path))
        families = sorted({run.get("run_name", run["name"]).split("/", 1)[0] for run in data["benchmarks"]})
        contexts.append((data["context"], families))
        for run in data["benchmarks"]:
            if run.get("run_type") == "aggregate" and run.get("aggregate_name") != "median":
                continue
            name = run.get("run_name", run["name"]).replace("/iterations:1", "").replace("/iterations:3", "")
            runs[name] = run
    return runs, contexts


def seconds(run, key="real_time"):
    return run[key] * UNITS[run["time_unit"]]


def conversion_tables(runs):
    cases = OrderedDict()
    for name, run in runs.items():
        if name.startswith(("BM_HToV_", "BM_VToH_")):
            case, backend = name.rsplit("/", 1)
            cases.setdefault(case, {})[backend] = (seconds(run), run)
    for case, backends in cases.items():
        baseline = backends.get("dd", (None,))[0]
        print(f"### {case}\n")
        print("| backend | median | time / dd time | vertices | facets | correct | exact fallback |")
        print("| --- | ---: | ---: | ---: | ---: | :---: | :---: |")
        for backend, (time, run) in sorted(backends.items(), key=lambda item: item[1][0]):
            ratio = f"{time / baseline:.1f}×" if baseline else "—"
            print(f"| {backend} | {pretty(time)} | {ratio} | {int(run.get('vertices', 0))} | "
                  f"{int(run.get('facets', 0))} | {'yes' if run.get('correct') == 1 else '**no**'} | "
                  f"{'yes' if run.get('exact_fallback') == 1 else 'no'} |")
        print()
    return cases


def wrench_tables(runs):
    for family, (ours, baseline) in BASELINES.items():
        names = [n for n in runs if n.split("/", 1)[0] == family]
        if not names:
            continue
        key = "real_time" if family in WALL_CLOCK else "cpu_time"
        print(f"### {family}\n")
        print(f"| benchmark | median {'wall-clock' if key == 'real_time' else 'CPU'} time | baseline ({baseline}) "
              f"| times faster |")
        print("| --- | ---: | ---: | ---: |")
        for name in names:
            parts = name.split("/")
            if baseline in parts:
                continue
            time = seconds(runs[name], key)
            counters = ", ".join(f"{counter} {runs[name][counter]:.4g}"
                                 for counter in ("facets", "vertices", "pivots", "samples_per_s", "stances_per_s")
                                 if counter in runs[name])
            label = f"`{name}`" + (f" ({counters})" if counters else "")
            other = "/".join(baseline if p == ours else p for p in parts)
            if ours in parts and other in runs:
                base = seconds(runs[other], key)
                print(f"| {label} | {pretty(time)} | {pretty(base)} | {base / time:.1f}× |")
            else:
                print(f"| {label} | {pretty(time)} | — | — |")
        print()


def figure(cases, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    backends = sorted({b for backends in cases.values() for b in backends})
    fig, ax = plt.subplots(figsize=(8, 3.5))
    width = 0.8 / max(1, len(backends))
    for k, backend in enumerate(backends):
        xs = [c + k * width for c, case in enumerate(cases) if backend in cases[case]]
        ys = [cases[case][backend][0] for case in cases if backend in cases[case]]
        ax.bar(xs, ys, width, label=backend)
    ax.set_yscale("log")
    ax.set_ylabel("median time (s)")
    ax.set_xticks([c + 0.4 - width / 2 for c in range(len(cases))])
    ax.set_xticklabels([case.replace("BM_", "") for case in cases], rotation=20, ha="right", fontsize=8)
    ax.legend(fontsize=8, ncol=3)
    ax.set_title("H/V conversions by backend, same run (lower is faster)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("json", nargs="+")
    parser.add_argument("--figure", help="draw the conversion comparison to this PNG")
    args = parser.parse_args()
    runs, contexts = medians(args.json)
    for context, families in contexts:
        print(f"Machine: {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz, "
              f"load average {', '.join(f'{x:.2f}' for x in context.get('load_avg', []))}; "
              f"{context['date']}: {', '.join(families)}.\n")
    cases = conversion_tables(runs)
    wrench_tables(runs)
    if args.figure and cases:
        figure(cases, args.figure)


if __name__ == "__main__":
    main()
