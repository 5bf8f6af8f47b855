"""Labelled stance datasets on a Dask cluster (docs/scale.md).

An index range of a sampling spec's stances is cut into shards; each Dask
task labels its shard with the C++ batch (the GIL released inside) and
writes it as one HDF5 file, whole or not at all (a temporary name, then a
rename), or returns its columns. Stance i depends only on (seed, i), so the
result is the same as one serial call, bit for bit, however the range is cut
and wherever each shard runs. A shard whose worker dies is run again by
Dask; since a file appears only complete, each shard is in the dataset once.
"""
import glob
import json
import os

import numpy as np

_MANIFEST = "manifest.json"


def _ranges(first, count, shard_size):
    if shard_size < 1:
        raise ValueError(f"shard_size must be >= 1, got {shard_size}")
    return [(start, min(shard_size, first + count - start)) for start in range(first, first + count, shard_size)]


def _spec_text(spec):
    """The spec as JSON text with every default written out (what each task reads)."""
    from . import sample_stances

    return sample_stances(spec, count=0)["spec"]


def _write_shard(spec_text, first, count, threads, directory):
    from . import write_stance_dataset

    path = os.path.join(directory, f"shard-{first:012d}.h5")
    write_stance_dataset(path, json.loads(spec_text), first=first, count=count, threads=threads)
    return {"path": os.path.basename(path), "first": first, "count": count}


def _label_shard(spec_text, first, count, threads):
    from . import sample_stances

    return sample_stances(json.loads(spec_text), first=first, count=count, threads=threads)


def _run_shards(client, spec, count, first, shard_size, threads_per_task, task, *arguments):
    """task(spec text, first, count, threads, *arguments) on each shard, retried
    by Dask; the spec text, the count and the shards' results in index order."""
    text = _spec_text(spec)
    count = json.loads(text)["count"] if count is None else count
    futures = [client.submit(task, text, start, n, threads_per_task, *arguments, retries=3, pure=False)
               for start, n in _ranges(first, count, shard_size)]
    return text, count, client.gather(futures)


_SHARD_PARAMETERS = """spec : str or dict
        The sampling spec (docs/scale.md): a JSON file's path, or its dict.
    count : int, optional
        How many stances (default: the spec's count).
    first : int, default 0
        Index of the first stance.
    shard_size : int, default 50000
        Stances per task.
    threads_per_task : int, default 1
        Threads each task labels on."""


def _with_shard_parameters(function):
    """Puts the shard parameters' descriptions where the docstring says {shard_parameters}."""
    function.__doc__ = function.__doc__.replace("{shard_parameters}", _SHARD_PARAMETERS)
    return function


@_with_shard_parameters
def label_dataset(client, spec, directory, count=None, first=0, shard_size=50_000, threads_per_task=1):
    """Labels stances of a spec on a Dask cluster, one HDF5 shard per task, and writes a manifest.

    Parameters
    ----------
    client : dask.distributed.Client
        The cluster to run on (its workers must see `directory`).
    directory : str
        Where the shards (shard-FIRST.h5) and manifest.json go, and nothing
        else (a killed worker's partial shard is removed); created if missing.
    {shard_parameters}

    Returns
    -------
    str
        The manifest's path: the spec and each shard's file, first index and count.
    """
    os.makedirs(directory, exist_ok=True)
    text, count, shards = _run_shards(client, spec, count, first, shard_size, threads_per_task, _write_shard,
                                      directory)
    manifest = {"format": "actpoly stance dataset manifest 1", "spec": json.loads(text), "first": first,
                "count": count, "shards": sorted(shards, key=lambda s: s["first"])}
    # A worker killed while writing a shard leaves its temporary behind
    # (shard-FIRST.h5.part-PID); the shard has since been written again.
    for shard in manifest["shards"]:
        for stale in glob.glob(os.path.join(glob.escape(directory), glob.escape(shard["path"]) + ".part-*")):
            os.remove(stale)
    path = os.path.join(directory, _MANIFEST)
    with open(path + ".part", "w", encoding="utf-8") as file:
        json.dump(manifest, file, indent=2)
    os.replace(path + ".part", path)
    return path


@_with_shard_parameters
def label_arrays(client, spec, count=None, first=0, shard_size=50_000, threads_per_task=1):
    """Labels stances of a spec on a Dask cluster and gathers their columns.

    Parameters
    ----------
    client : dask.distributed.Client
        The cluster to run on.
    {shard_parameters}

    Returns
    -------
    dict
        The columns of `actpoly.sample_stances` over the whole range, equal
        to one serial call's.
    """
    return _concatenate(_run_shards(client, spec, count, first, shard_size, threads_per_task, _label_shard)[2])


def _concatenate(parts):
    out = {}
    for key, value in parts[0].items():
        if isinstance(value, np.ndarray):
            out[key] = np.concatenate([p[key] for p in parts])
        elif isinstance(value, list) and key not in ("legs",):
            out[key] = [x for p in parts for x in p[key]]
        else:
            out[key] = value
    return out


def read_dataset(manifest):
    """Reads a dataset that `label_dataset` (or shards of `actpoly sample`) wrote.

    Parameters
    ----------
    manifest : str
        The manifest's path.

    Returns
    -------
    dict
        Each HDF5 column over all shards in index order (numpy arrays;
        binding and reason as arrays of str), and legs and spec.
    """
    import h5py

    with open(manifest, encoding="utf-8") as file:
        description = json.load(file)
    directory = os.path.dirname(manifest)
    parts = []
    for shard in description["shards"]:
        with h5py.File(os.path.join(directory, shard["path"]), "r") as f:
            part = {key: (f[key].asstr()[()] if f[key].dtype.kind == "O" else f[key][()]) for key in f}
            part["legs"] = f.attrs["legs"].split(",")
            part["spec"] = f.attrs["spec"]
        parts.append(part)
    return _concatenate(parts)
