"""What the Python benchmarks share: the fastest of repeated calls of two
functions, taken in turns (so that a shared machine's noise falls on both
alike)."""
import time


def pair_times(f, g, runs, clock=time.process_time):
    """The fastest of runs calls of f and of g, taken in turns."""
    f()
    g()
    tf = tg = float("inf")
    for _ in range(runs):
        t0 = clock()
        f()
        t1 = clock()
        g()
        t2 = clock()
        tf, tg = min(tf, t1 - t0), min(tg, t2 - t1)
    return tf, tg
