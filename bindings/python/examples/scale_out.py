"""Map an estimation over many match sets: in one process, with
multiprocessing, and with a Dask cluster.

    PYTHONPATH=build/bindings/python:bindings/python \\
        python3 bindings/python/examples/scale_out.py [n_sets] [workers]

Every p2geom result type pickles, so the estimator can be shipped to worker
processes as it is: ``functools.partial(p2geom.homography, method="ml")``
travels by reference (the workers import p2geom), the match sets and the
(H, RefineInfo) results by value.  The C calls release the GIL, so threads
scale too (see the README's "Scaling out").
"""
import functools
import multiprocessing
import sys
import time

import numpy as np

import p2geom

#: the estimator every backend maps: the DLT and the maximum-likelihood
#: refinement of the transfer error, H in its natural form
ESTIMATE = functools.partial(p2geom.homography, method="ml", noise="second")


def match_sets(n_sets, n_points=100, seed=20261216):
    """n_sets synthetic (src, dst) pairs: points of a 640×480 image, a random
    mild perspective, one pixel of noise in dst."""
    rng = np.random.default_rng(seed)
    sets = []
    for _ in range(n_sets):
        h = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
        h[:2] += rng.normal(0, [0.05, 0.05, 20.0], (2, 3))
        h[2, :2] = rng.normal(0, 1e-4, 2)
        src = rng.uniform(0, [640, 480], (n_points, 2))
        dst = p2geom.map_points(h, src) + rng.normal(0, 1.0, (n_points, 2))
        sets.append((src, dst))
    return sets


def run_serial(sets):
    return [ESTIMATE(s, d) for s, d in sets]


def run_multiprocessing(sets, workers):
    # fork where there is one: the workers start in milliseconds
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("fork" if "fork" in methods else None)
    with ctx.Pool(workers) as pool:
        return pool.starmap(ESTIMATE, sets, chunksize=max(1, len(sets) // (4 * workers)))


def dask_cluster(workers):
    """A dask.distributed LocalCluster of `workers` single-threaded worker
    processes and its client."""
    from dask.distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return cluster, Client(cluster)


def run_dask(client, sets):
    futures = client.map(ESTIMATE, [s for s, _ in sets], [d for _, d in sets], pure=False)
    return client.gather(futures)


def timed(f, *args):
    t = time.perf_counter()
    r = f(*args)
    return r, time.perf_counter() - t


def main(n_sets=1000, max_workers=2, out=sys.stdout, use_dask=True):
    sets = match_sets(n_sets)
    ref, t = timed(run_serial, sets)
    print(f"{n_sets} match sets of {len(sets[0][0])} points, homography(method='ml')", file=out)
    print(f"  serial                    {t:7.3f} s", file=out)
    times = {"serial": t}
    for w in range(1, max_workers + 1):
        r, t = timed(run_multiprocessing, sets, w)
        assert all(np.array_equal(a[0], b[0]) for a, b in zip(r, ref))
        times[f"multiprocessing {w}"] = t
        print(f"  multiprocessing, {w} worker{'s' if w > 1 else ' '} {t:7.3f} s", file=out)
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        print("  dask: not installed (pip install 'dask[distributed]')", file=out)
        return times
    if not use_dask:
        return times
    for w in range(1, max_workers + 1):
        cluster, client = dask_cluster(w)
        try:
            run_dask(client, sets[:10])  # the workers import p2geom once, outside the timing
            r, t = timed(run_dask, client, sets)
        finally:
            client.close()
            cluster.close()
        assert all(np.array_equal(a[0], b[0]) for a, b in zip(r, ref))
        times[f"dask {w}"] = t
        print(f"  dask LocalCluster, {w} worker{'s' if w > 1 else ' '} {t:6.3f} s", file=out)
    return times


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
