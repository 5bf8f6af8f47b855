#!/usr/bin/python3
"""Dask against the thread pool on the same machine: stances/s labelling
examples/datasets/hyq_stances.json's stances, interleaved repetitions of
  pool: actpoly.sample_stances(spec, count=N, threads=W) in this process,
  dask: actpoly.distributed.label_arrays on a LocalCluster of W worker
        processes (one thread each), shards of N / (4 W),
and the ratio of medians. The two must give the same labels (checked).

    PYTHONPATH=build/python bench/dask_throughput.py [--count 200000] [--workers 2] [--repetitions 3]
"""
import argparse
import os
import statistics
import time

import numpy as np
from distributed import Client, LocalCluster

import actpoly
import actpoly.distributed

SPEC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "datasets", "hyq_stances.json")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200_000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--repetitions", type=int, default=3)
    args = parser.parse_args()
    shard = max(1, args.count // (4 * args.workers))
    pool, dask = [], []
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=None,
                      silence_logs=40) as cluster, Client(cluster) as client:
        actpoly.distributed.label_arrays(client, SPEC, count=1000, shard_size=500)  # workers warm
        for _ in range(args.repetitions):
            start = time.perf_counter()
            serial = actpoly.sample_stances(SPEC, count=args.count, threads=args.workers)
            pool.append(args.count / (time.perf_counter() - start))
            start = time.perf_counter()
            spread = actpoly.distributed.label_arrays(client, SPEC, count=args.count, shard_size=shard)
            dask.append(args.count / (time.perf_counter() - start))
            assert np.array_equal(serial["margin"], spread["margin"], equal_nan=True)
    p, d = statistics.median(pool), statistics.median(dask)
    print(f"{args.count} stances, {args.workers} threads / workers, median of {args.repetitions}:")
    print(f"  thread pool {p:,.0f} stances/s   dask {d:,.0f} stances/s   dask / pool {d / p:.2f}")


if __name__ == "__main__":
    main()
