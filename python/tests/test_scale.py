"""Many stances at once: the same bits for any thread count, shard or Dask
worker; HDF5 datasets written whole; a killed worker's shard run again."""
import os
import signal
import threading
import time

import h5py
import numpy as np
import pytest

import actpoly
import actpoly.distributed

SOURCE = os.environ.get("ACTPOLY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SPEC = os.path.join(SOURCE, "examples", "datasets", "hyq_stances.json")
COLUMNS = ["index", "feet", "com", "roll", "pitch", "mu", "torque_scale", "feasible", "margin", "max_normal_force"]


def assert_same(a, b):
    for key in COLUMNS:
        assert np.array_equal(a[key], b[key], equal_nan=a[key].dtype.kind == "f"), key
    assert list(a["binding"]) == list(b["binding"]) and list(a["reason"]) == list(b["reason"])


@pytest.fixture(scope="module")
def serial():
    return actpoly.sample_stances(SPEC, count=1200)


def test_labels_do_not_depend_on_threads_or_shards(serial):
    assert 100 < serial["feasible"].sum() < 1100
    for threads in (2, 7):
        assert_same(serial, actpoly.sample_stances(SPEC, count=1200, threads=threads))
    parts = [actpoly.sample_stances(SPEC, first=start, count=400, threads=2) for start in (0, 400, 800)]
    assert_same(serial, actpoly.distributed._concatenate(parts))


def test_label_stances_takes_arrays_and_agrees_with_the_sampled_labels(serial):
    feet = {leg: serial["feet"][:, i, :] for i, leg in enumerate(serial["legs"])}
    labels = actpoly.label_stances(actpoly.make_hyq(), feet, serial["com"], 85.0, roll=serial["roll"],
                                   pitch=serial["pitch"], mu=serial["mu"], torque_scale=serial["torque_scale"],
                                   threads=2)
    assert labels.feasible.shape == (1200,) and labels.max_normal_force.shape == (1200, 4)
    # The same stances up to the rounding of roll and pitch read back from the base's rotation.
    finite = np.isfinite(serial["margin"])
    assert np.array_equal(np.isfinite(labels.margin), finite)
    assert np.allclose(labels.margin[finite], serial["margin"][finite], atol=1e-6)
    with pytest.raises(ValueError, match="mu must be a number or have n = 1200 entries"):
        actpoly.label_stances(actpoly.make_hyq(), feet, serial["com"], 85.0, mu=[0.5, 0.6])


def test_a_dataset_file_holds_the_labels_and_its_spec(serial, tmp_path):
    path = str(tmp_path / "stances.h5")
    actpoly.write_stance_dataset(path, SPEC, count=1200, threads=2)
    with h5py.File(path, "r") as f:
        assert f.attrs["format"] == "actpoly stance dataset 1" and f.attrs["count"] == 1200
        assert f.attrs["legs"] == "LF,RF,LH,RH" and '"seed": 20261218' in f.attrs["spec"]
        assert f["feasible"].dtype == bool and f["feet"].shape == (1200, 4, 3)
        for key in COLUMNS:
            assert np.array_equal(f[key][()], serial[key], equal_nan=f[key].dtype.kind == "f"), key
        assert list(f["binding"].asstr()[()]) == serial["binding"]
    assert sorted(os.listdir(tmp_path)) == ["stances.h5"]  # no temporary left
    with pytest.raises(ValueError, match="no directory"):
        actpoly.write_stance_dataset(str(tmp_path / "missing" / "x.h5"), SPEC, count=3)
    with pytest.raises(ValueError, match=r"spec: mu: must be \[min, max\]"):
        actpoly.sample_stances({"robot": "hyq", "feet": {"LF": [0.35, 0.25, -0.55]}, "mu": [1.0, 0.2]})


def test_calls_from_several_python_threads_give_the_serial_labels(serial, tmp_path):
    # Each call releases the GIL and labels on two threads of its own, while
    # the others run: the batch, the arrays' labelling, a dataset file and
    # the Dask tasks' own functions, as a threaded worker would run them.
    spec_text = actpoly.distributed._spec_text(SPEC)
    feet = {leg: serial["feet"][:400, i, :] for i, leg in enumerate(serial["legs"])}
    alone = actpoly.label_stances(actpoly.make_hyq(), feet, serial["com"][:400], 85.0, roll=serial["roll"][:400],
                                  pitch=serial["pitch"][:400], mu=serial["mu"][:400],
                                  torque_scale=serial["torque_scale"][:400])
    calls = {
        "sample": lambda: actpoly.sample_stances(SPEC, first=400, count=400, threads=2),
        "shard": lambda: actpoly.distributed._label_shard(spec_text, 800, 400, 2),
        "file": lambda: actpoly.distributed._write_shard(spec_text, 0, 400, 2, str(tmp_path)),
        "arrays": lambda: actpoly.label_stances(actpoly.make_hyq(), feet, serial["com"][:400], 85.0,
                                                roll=serial["roll"][:400], pitch=serial["pitch"][:400],
                                                mu=serial["mu"][:400], torque_scale=serial["torque_scale"][:400],
                                                threads=2),
    }
    results, errors = {}, []

    def run(name):
        try:
            results[name] = calls[name]()
        except Exception as error:  # noqa: BLE001 - reported below, with the call's name
            errors.append((name, error))

    threads = [threading.Thread(target=run, args=(name,)) for name in calls]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors, errors
    def rows(first):
        return {key: serial[key][first:first + 400] for key in COLUMNS + ["binding", "reason"]}

    assert_same(rows(400), results["sample"])
    assert_same(rows(800), results["shard"])
    with h5py.File(tmp_path / results["file"]["path"], "r") as f:
        for key in COLUMNS:
            assert np.array_equal(f[key][()], serial[key][:400], equal_nan=f[key].dtype.kind == "f"), key
    for field in ("feasible", "margin", "max_normal_force"):
        assert np.array_equal(getattr(results["arrays"], field), getattr(alone, field), equal_nan=True), field
    assert results["arrays"].binding == alone.binding


@pytest.fixture(scope="module")
def client():
    import distributed

    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                       silence_logs=40)
    with distributed.Client(cluster) as client:
        yield client
    cluster.close()


def test_a_dask_cluster_gives_the_serial_labels(client, serial):
    assert_same(serial, actpoly.distributed.label_arrays(client, SPEC, count=1200, shard_size=250))


def test_a_killed_worker_shard_is_run_again_and_written_once(client, tmp_path):
    count, shard_size = 6000, 500
    expected = actpoly.sample_stances(SPEC, count=count, threads=2)
    result = {}
    job = threading.Thread(target=lambda: result.update(manifest=actpoly.distributed.label_dataset(
        client, SPEC, str(tmp_path), count=count, shard_size=shard_size)))
    job.start()
    deadline = time.time() + 120
    while not any(name.startswith("shard-") and name.endswith(".h5") for name in os.listdir(tmp_path)):
        assert time.time() < deadline, "no shard appeared"
        time.sleep(0.02)
    pids = client.run(os.getpid)
    os.kill(next(iter(pids.values())), signal.SIGKILL)
    job.join(timeout=300)
    assert "manifest" in result
    dataset = actpoly.distributed.read_dataset(result["manifest"])
    assert_same(expected, dataset)
    shards = sorted(n for n in os.listdir(tmp_path) if n.startswith("shard-"))
    assert len(shards) == count // shard_size and all(n.endswith(".h5") for n in shards)
