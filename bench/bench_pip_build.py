"""The pip-built binding against the meson-built one, in the same run: the
time of p2geom.warp, u8 1920 x 1080, bicubic (and bilinear), 1 and 3
channels, one thread, in the p2geom that pip installed into this Python
(CPython's CFLAGS, -fwrapv included) and in the one of a meson build
directory.  Each side runs in a child process of its own (one process
cannot import both), the two taken in turns `rounds` times; each child
reports the fastest of its calls (process CPU time), and the figure of a
side is the fastest over the rounds: the least disturbed measure of a
kernel's cost on a shared machine, where a median still moves by 30%.  A
bench, not a test: it fails (exit status 1) when the pip build's bicubic
time (the geometric mean of 1 and 3 channels) is above 1.15 times the meson
build's, the check CI runs (.ci/run).

    python bench/bench_pip_build.py BUILD_DIR [rounds]

with the python of the environment the wheel or `pip install
./bindings/python` went into (numpy comes with it).
"""
import json
import os
import pathlib
import statistics
import subprocess
import sys

LIMIT = 1.15
CALLS = 15  # timed calls of each case in one child

CHILD = r"""
import json, time
import numpy as np
import p2geom as p2
h, w = 1080, 1920
y, x = np.mgrid[0:h, 0:w].astype(np.float32)
base = 0.5 + 0.25 * np.sin(x / 9) * np.cos(y / 13) + 0.2 * np.sin((x + 0.7 * y) / 31)
one = np.round(base * 255).astype(np.uint8)
three = np.ascontiguousarray(np.stack([one, one[::-1], one[:, ::-1]], -1))
H = np.array([[0.93, 0.08, 40.0], [-0.05, 0.97, 30.0], [4e-5, 6e-5, 1.0]])
import p2geom._p2geom as ext
out = {"module": ext.__file__}
for name, img in (("1ch", one), ("3ch", three)):
    dst = np.empty_like(img)
    for interp in ("bicubic", "bilinear"):
        f = lambda: p2.warp(img, H, interpolation=interp, out=dst, threads=1)
        f()
        best = float("inf")
        for _ in range(RUNS):
            t0 = time.process_time()
            f()
            best = min(best, time.process_time() - t0)
        out[f"{interp} {name}"] = 1e3 * best
print(json.dumps(out))
"""


def child(env, runs):
    code = CHILD.replace("RUNS", str(runs))
    r = subprocess.run([sys.executable, "-c", code], env=env, cwd="/", check=True,
                       capture_output=True, text=True)
    return json.loads(r.stdout)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    build = pathlib.Path(sys.argv[1]).resolve()
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    src = pathlib.Path(__file__).resolve().parent.parent
    base = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    meson_env = dict(base, PYTHONPATH=f"{build / 'bindings' / 'python'}:{src / 'bindings' / 'python'}")
    sides = {"pip": [], "meson": []}
    for _ in range(rounds):
        sides["meson"].append(child(meson_env, CALLS))
        sides["pip"].append(child(base, CALLS))
    mods = {s: r[0]["module"] for s, r in sides.items()}
    if str(build) not in mods["meson"] or str(build) in mods["pip"]:
        sys.exit(f"bench_pip_build: not the two builds: {mods}")
    print(f"pip build: {mods['pip']}\nmeson build: {mods['meson']}")
    print(f"u8 1920x1080, one thread, fastest over {rounds} rounds of {CALLS} calls, CPU ms")
    print(f"{'case':14} {'pip':>8} {'meson':>8} {'pip/meson':>9}")
    bicubic = []
    for key in [k for k in sides["pip"][0] if k != "module"]:
        p = min(r[key] for r in sides["pip"])
        m = min(r[key] for r in sides["meson"])
        if key.startswith("bicubic"):
            bicubic.append(p / m)
        print(f"{key:14} {p:8.2f} {m:8.2f} {p / m:9.2f}")
    worst = statistics.geometric_mean(bicubic)
    ok = worst <= LIMIT
    print(f"bicubic pip/meson {worst:.2f}: {'within' if ok else 'ABOVE'} {LIMIT}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
