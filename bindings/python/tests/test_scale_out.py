"""The scale-out example runs: 1,000 estimations mapped with
multiprocessing and with a Dask LocalCluster of 1 and 2 workers, each
giving the serial results bit for bit."""
import importlib.util
import io
import pathlib

import numpy as np
import pytest

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "scale_out.py"


def load():
    spec = importlib.util.spec_from_file_location("scale_out", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_multiprocessing_matches_serial():
    ex = load()
    sets = ex.match_sets(1000)
    ref = ex.run_serial(sets)
    for w in (1, 2):
        got = ex.run_multiprocessing(sets, w)
        assert len(got) == 1000
        assert all(np.array_equal(a[0], b[0]) and a[1] == b[1] for a, b in zip(got, ref))


def test_dask_matches_serial():
    pytest.importorskip("dask.distributed")  # the only reason to skip
    ex = load()
    sets = ex.match_sets(1000)
    ref = ex.run_serial(sets)
    for w in (1, 2):
        cluster, client = ex.dask_cluster(w)
        try:
            got = ex.run_dask(client, sets)
        finally:
            client.close()
            cluster.close()
        assert all(np.array_equal(a[0], b[0]) and a[1] == b[1] for a, b in zip(got, ref))


def test_example_main_prints_the_wall_times():
    ex = load()
    buf = io.StringIO()
    times = ex.main(200, 2, out=buf, use_dask=False)  # the clusters: test_dask_matches_serial
    assert "multiprocessing 2" in times and "multiprocessing, 2 workers" in buf.getvalue()
