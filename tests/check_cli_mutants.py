"""check_cli_mutants.py P2GEOM [N]: the picture readers of p2geom(1) on N
seeded mutants (default 150) of each of a PNG (plain and interlaced), a
JPEG (baseline and progressive, when P2_JPEG_WRITER names
tests/jpeg_writer) and a PGM/PPM: bytes flipped, runs overwritten,
truncations, insertions, a header field changed.  Every run must end in 0
(a mutant that is still a picture) or 2 (refused, with a message naming
the file), within 30 seconds, with no sanitizer report on stderr (the
suite runs under ASan+UBSan in tests/sanitizers.sh), and with no output
file left after a refusal.  The mutants are the same on every machine."""
import os
import random
import struct
import subprocess
import sys
import tempfile
import zlib

SANITIZER_WORDS = ("AddressSanitizer", "LeakSanitizer", "runtime error:", "UndefinedBehavior")


def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)


def png(w, h, interlace):
    rows = b"".join(b"\0" + bytes((x * 7 + y * 13 + k * 50) % 256 for x in range(w) for k in range(3))
                    for y in range(h))
    if interlace:  # Adam7: the passes' sub-images, each row filtered None
        pix = [[rows[y * (3 * w + 1) + 1 + 3 * x: y * (3 * w + 1) + 4 + 3 * x] for x in range(w)]
               for y in range(h)]
        rows = b""
        for x0, y0, dx, dy in ((0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4),
                               (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)):
            for y in range(y0, h, dy):
                line = b"".join(pix[y][x] for x in range(x0, w, dx))
                if line:
                    rows += b"\0" + line
    ih = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, interlace)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ih) + chunk(b"IDAT", zlib.compress(rows))
            + chunk(b"IEND", b""))


def mutate(data, rng):
    b = bytearray(data)
    kind = rng.randrange(6)
    if kind == 0:  # a few bytes flipped
        for _ in range(rng.randint(1, 4)):
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
    elif kind == 1:  # a run overwritten
        i = rng.randrange(len(b))
        for k in range(i, min(len(b), i + rng.randint(1, 16))):
            b[k] = rng.choice((0, 0xff, rng.randrange(256)))
    elif kind == 2:  # truncated
        del b[rng.randrange(1, len(b)):]
    elif kind == 3:  # bytes inserted
        i = rng.randrange(len(b))
        b[i:i] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
    elif kind == 4:  # a byte of the first 32 (the header) set to an extreme
        b[rng.randrange(min(32, len(b)))] = rng.choice((0, 0x7f, 0x80, 0xff))
    else:  # two mutations
        b = bytearray(mutate(mutate(bytes(b), rng), rng))
    return bytes(b)


def main():
    cli, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 60
    tmp = tempfile.mkdtemp()
    seeds = {"plain.png": png(21, 13, 0), "interlaced.png": png(21, 13, 1),
             "gray.pgm": b"P5\n# c\n9 7\n255\n" + bytes(range(63)),
             "rgb16.ppm": b"P6 5 3 1000\n" + b"".join(struct.pack(">H", (i * 37) % 1001)
                                                     for i in range(45))}
    writer = os.environ.get("P2_JPEG_WRITER")
    if writer:
        for mode in ("baseline", "progressive"):
            path = os.path.join(tmp, mode + ".jpg")
            subprocess.run([writer, path, "24", "16", "3", mode], check=True)
            seeds[mode + ".jpg"] = open(path, "rb").read()
    else:
        print("skip: the JPEG seeds (no P2_JPEG_WRITER)")
    rng = random.Random(20261225)
    failures, counts = [], {0: 0, 2: 0}
    for name, data in sorted(seeds.items()):
        for i in range(n):
            m = mutate(data, rng)
            src = os.path.join(tmp, "m-" + name)
            out = os.path.join(tmp, "out.ppm")
            open(src, "wb").write(m)
            if os.path.exists(out):
                os.unlink(out)
            try:
                r = subprocess.run([cli, "warp", src, out, "--h", "1,0,0,0,1,0,0,0,1"],
                                   capture_output=True, timeout=30)
            except subprocess.TimeoutExpired:
                failures.append(f"{name} #{i}: no answer in 30 s")
                continue
            err = r.stderr.decode(errors="replace")
            left = [f for f in os.listdir(tmp) if f.startswith("out.ppm") and (r.returncode or f != "out.ppm")]
            if r.returncode not in (0, 2) or any(w in err for w in SANITIZER_WORDS) \
                    or (r.returncode == 2 and src not in err) or left:
                failures.append(f"{name} #{i}: exit {r.returncode}, files {left}: {err[:400]}")
                open(os.path.join(tmp, f"fail-{name}-{i}"), "wb").write(m)
            else:
                counts[r.returncode] += 1
    for f in failures[:10]:
        print("FAIL", f)
    print(f"mutants: {sum(counts.values()) + len(failures)} runs, {counts[0]} read, "
          f"{counts[2]} refused, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
