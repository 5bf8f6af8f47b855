#!/usr/bin/env python3
"""Labels HyQ stances on a Dask cluster and learns feasibility from them.

The seed's trade-off, measured: a classifier trained offline on exact labels
against actpoly's own exact query. Stances come from
examples/datasets/hyq_stances.json (feet, CoM, base roll and pitch, friction
and torque limits varying); each label is the lifted LP's verdict.

    PYTHONPATH=build/python python3 examples/python/dataset_dask.py [--count 1000000] [--workers 2] [--out DIR]

With --scheduler ADDRESS it uses a running cluster (`dask scheduler`, `dask
worker ADDRESS` on each machine; see docs/scale.md) instead of a local one.
"""
import argparse
import os
import tempfile
import time

import numpy as np
from distributed import Client, LocalCluster
from sklearn.ensemble import HistGradientBoostingClassifier

import actpoly
import actpoly.distributed

SPEC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "datasets", "hyq_stances.json")


def features(data):
    """One row per stance: the feet (12), the CoM (3), roll, pitch, mu, torque_scale."""
    n = len(data["index"])
    return np.hstack([data["feet"].reshape(n, -1), data["com"], data["roll"][:, None], data["pitch"][:, None],
                      data["mu"][:, None], data["torque_scale"][:, None]])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=1_000_000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--shard-size", type=int, default=50_000)
    parser.add_argument("--scheduler", help="the address of a running Dask scheduler")
    parser.add_argument("--out", help="where the shards go (default: a temporary directory)")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as scratch:
        directory = args.out or scratch
        cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1,
                                                           dashboard_address=None, silence_logs=40)
        with Client(args.scheduler or cluster) as client:
            start = time.perf_counter()
            manifest = actpoly.distributed.label_dataset(client, SPEC, directory, count=args.count,
                                                         shard_size=min(args.shard_size, args.count))
            labelling = time.perf_counter() - start
        if cluster:
            cluster.close()
        data = actpoly.distributed.read_dataset(manifest)

    X, y = features(data), data["feasible"]
    print(f"labelled {args.count} stances in {labelling:.1f} s ({args.count / labelling:,.0f} stances/s), "
          f"{y.mean():.1%} feasible")
    split = int(0.8 * len(y))
    model = HistGradientBoostingClassifier(max_iter=200, random_state=0).fit(X[:split], y[:split])
    start = time.perf_counter()
    predicted = model.predict(X[split:])
    learned_us = 1e6 * (time.perf_counter() - start) / len(predicted)
    accuracy = float(np.mean(predicted == y[split:]))

    sample = slice(split, split + min(2000, len(y) - split))
    feet = {leg: data["feet"][sample, i, :] for i, leg in enumerate(data["legs"])}
    start = time.perf_counter()
    exact = actpoly.label_stances(actpoly.make_hyq(), feet, data["com"][sample], 85.0, roll=data["roll"][sample],
                                  pitch=data["pitch"][sample], mu=data["mu"][sample],
                                  torque_scale=data["torque_scale"][sample])
    exact_us = 1e6 * (time.perf_counter() - start) / len(exact.margin)
    agree = float(np.mean(exact.feasible == y[sample]))
    print(f"learned: accuracy {accuracy:.2%} on {len(predicted)} held-out stances, {learned_us:.2f} µs per query "
          f"(batched)")
    print(f"exact:   accuracy 100% by construction ({agree:.2%} agreement with the stored labels), "
          f"{exact_us:.1f} µs per stance on one thread (IK, force sets, lifted LP)")
    assert accuracy > 0.8, "the classifier learned nothing"
    assert agree > 0.999


if __name__ == "__main__":
    main()
