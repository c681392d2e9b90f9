"""The pictures of the README (docs/photo.png, docs/rectified.png, and the
automatic pipeline docs/auto_photo.png, docs/auto_segments.png,
docs/auto_frontal.png) are what
`p2geom demo --image` produces: the demo is run into a temporary directory
and its pixels compared with the committed files, decoded here with zlib
alone (the tool writes unfiltered rows; PGM/PPM when built without libpng).
"""
import argparse
import pathlib
import struct
import subprocess
import sys
import tempfile
import zlib

CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}


def png_pixels(path):
    """(width, height, channels, bytes) of an 8-bit PNG with unfiltered rows."""
    data = pathlib.Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, head = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            head = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = head
    if depth != 8 or interlace or ctype not in CHANNELS:
        raise ValueError(f"{path}: not an 8-bit non-interlaced gray/RGB(A) PNG")
    c = CHANNELS[ctype]
    raw, row = zlib.decompress(idat), w * c
    out = bytearray()
    for y in range(h):
        line = raw[y * (row + 1):(y + 1) * (row + 1)]
        if line[0] != 0:
            raise ValueError(f"{path}: row {y} is filtered ({line[0]}): not written by p2geom")
        out += line[1:]
    return w, h, c, bytes(out)


def ppm_pixels(path):
    data = pathlib.Path(path).read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    magic, w, h, _ = fields[0], int(fields[1]), int(fields[2]), int(fields[3])
    c = 1 if magic == b"P5" else 3
    return w, h, c, data[pos + 1:pos + 1 + w * h * c]


def pixels(path):
    return png_pixels(path) if str(path).endswith(".png") else ppm_pixels(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True)
    ap.add_argument("--docs", required=True)
    a = ap.parse_args()
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([a.cli, "demo", "--image", tmp], check=True, stdout=subprocess.DEVNULL)
        for name in ("photo", "rectified", "auto_photo", "auto_segments", "auto_frontal"):
            made = next(pathlib.Path(tmp).glob(name + ".*"))
            want, got = pixels(pathlib.Path(a.docs) / (name + ".png")), pixels(made)
            if want[:3] != got[:3]:
                print(f"{name}: docs has {want[:3]}, the demo makes {got[:3]} (w, h, c)")
                bad += 1
            elif want[3] != got[3]:
                diff = sum(x != y for x, y in zip(want[3], got[3]))
                print(f"{name}: {diff} samples differ from docs/{name}.png; regenerate with "
                      f"`p2geom demo --image docs`")
                bad += 1
            else:
                print(f"{name}: docs/{name}.png is what the demo makes ({want[0]}x{want[1]})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
