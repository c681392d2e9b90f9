#!/bin/sh
# check_cli_files.sh P2GEOM [VALGRIND]: the picture files of p2geom warp
# and rectify.  Readers that distrust their input (corrupt, truncated and
# huge-declared PNG, JPEG and PGM/PPM files; maxval; one header grammar;
# interlaced PNG; EXIF orientation), an atomic writer (a full disk, a
# file-size limit mid-write: exit 1, no file left, an old file kept), and
# the options --border, --fill, --max-pixels, --quality, --size.  With
# VALGRIND (a command, e.g. "valgrind -q --leak-check=full
# --errors-for-leak-kinds=definite --error-exitcode=99"), every run of a
# corrupt file goes under it: an error or a leak fails the case.  With
# P2_JPEG_WRITER (tests/jpeg_writer), progressive and arithmetic-coded
# JPEGs too.
set -u
cli=$1
vg=${2:-}
fail=0
here=$(cd "$(dirname "$0")" && pwd)
case $cli in /*) ;; *) cli=$PWD/$cli ;; esac
jw=${P2_JPEG_WRITER:-}
case $jw in /* | "") ;; *) jw=$PWD/$jw ;; esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

. "$here/cli_check.sh"
id=1,0,0,0,1,0,0,0,1
# the build has JPEG, PNG (the demo writes PNG); CI's build has both
"$cli" warp --help | grep -q "JPEG" || { echo "FAIL: no JPEG in warp --help"; exit 1; }

# bad: a case run under VALGRIND when given
bad() {
    name=$1 want=$2 line=$3
    shift 3
    # shellcheck disable=SC2086
    check "$name" "$want" "$line" $vg "$@"
}
# no file left: neither OUT nor a temporary file next to it
nothing_left() {
    if ls -a | grep -q -e "^$1" ; then
        echo "FAIL $2: a file is left: $(ls -a | grep -e "^$1")"; fail=1
    else
        echo "ok $2-nothing-left"
    fi
}

python3 - <<'PY'
import struct, zlib

def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)

def png(name, w, h, color, rows, depth=8, interlace=0, raw=None):
    ih = struct.pack(">IIBBBBB", w, h, depth, color, 0, 0, interlace)
    data = raw if raw is not None else b"".join(b"\0" + r for r in rows)
    open(name, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ih)
                           + chunk(b"IDAT", zlib.compress(data)) + chunk(b"IEND", b""))

# a 13 x 11 RGB picture, plain and Adam7-interlaced
W, H = 13, 11
pix = [[((x * 19 + y * 7) % 256, (x * 3 + y * 29) % 256, (x * y * 5) % 256) for x in range(W)]
       for y in range(H)]
rows = [bytes(c for p in r for c in p) for r in pix]
png("plain.png", W, H, 2, rows)
passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2),
          (0, 1, 1, 2)]
raw = b""
for x0, y0, dx, dy in passes:
    for y in range(y0, H, dy):
        line = bytes(c for x in range(x0, W, dx) for c in pix[y][x])
        if line:
            raw += b"\0" + line
png("interlaced.png", W, H, 2, None, interlace=1, raw=raw)
# RGBA, 16-bit gray
png("rgba.png", 3, 2, 6, [bytes(range(12)), bytes(range(12, 24))])
png("gray16.png", 2, 2, 0, [b"\x01\x00\xff\xff", b"\x00\x00\x80\x00"], depth=16)
# 74 bytes that declare 100000 x 100000 pixels
png("huge.png", 100000, 100000, 2, None, raw=b"\0" * 64)
# a panorama wider than libpng's default limit of 10^6 a side
png("wide.png", 1100000, 1, 0, [bytes(1100000)])
# too little image data for its header
png("short.png", 64, 48, 2, None, raw=b"\0" * 100)
# a CRC error in IDAT
b = bytearray(open("plain.png", "rb").read())
b[b.index(b"IDAT") + 6] ^= 0x55
open("crc.png", "wb").write(bytes(b))
# PGM/PPM
open("huge.ppm", "wb").write(b"P6\n100000 100000\n255\n" + b"\0" * 100)
open("big.ppm", "wb").write(b"P6\n10000 10000\n255\nabc")
open("max1000.pgm", "wb").write(b"P5\n3 1\n1000\n" + struct.pack(">3H", 1000, 500, 0))
open("max15.pgm", "wb").write(b"P5 3 1 15\n" + bytes([15, 7, 0]))
open("over.pgm", "wb").write(b"P5\n3 1\n15\n" + bytes([15, 16, 0]))
open("over16.pgm", "wb").write(b"P5\n1 1\n1000\n" + struct.pack(">H", 1001))
open("maxval0.pgm", "wb").write(b"P5\n1 1\n0\n\0")
open("maxval70000.pgm", "wb").write(b"P5\n1 1\n70000\n\0\0")
open("nul.pgm", "wb").write(b"P5\n1\x001\n255\n\0")
open("x.pgm", "wb").write(b"P5\n2x1\n255\n\0\0")
open("comma.pgm", "wb").write(b"P5\n2,1\n255\n\0\0")
open("maxvalcomment.pgm", "wb").write(b"P5\n1 1\n255#c\n\0")
open("spaces.pgm", "wb").write(b"P5\t# a comment\r\n 2\v1 \f255\n\x01\x02")
open("plain.pgm", "wb").write(b"P2\n1 1\n255\n0\n")
open("text.txt", "wb").write(b"hello, world\n")
open("empty.pgm", "wb").write(b"")
open("trunc.ppm", "wb").write(b"P6\n2 2\n255\n" + b"\0" * 11)
PY

# ---- PGM/PPM: one grammar, maxval, declared sizes ------------------------
bad ppm-huge 2 "more than the limit of 268435456 (--max-pixels raises it)" "$cli" warp huge.ppm o.ppm --h $id
nothing_left o.ppm ppm-huge
bad ppm-huge-raised 2 "truncated: the header declares 100000x100000 pixels, 30000000000 bytes" "$cli" warp huge.ppm o.ppm --h $id --max-pixels 20000000000
bad ppm-declared-beyond-file 2 "but the file holds 3 bytes" "$cli" warp big.ppm o.ppm --h $id
bad ppm-truncated 2 "truncated" "$cli" warp trunc.ppm o.ppm --h $id
nothing_left o.ppm ppm-truncated
check ppm-maxval-1000 0 "" "$cli" warp max1000.pgm m.pgm --h $id
# 1000 500 0 of 1000 are 65535 32768 0 of 65535 (rounded), big-endian
[ "$(tail -c 6 m.pgm | od -An -tx1 | tr -d ' \n')" = "ffff80000000" ] && head -c 20 m.pgm | grep -q 65535 \
  && echo "ok ppm-maxval-1000-scaled" || { echo "FAIL ppm-maxval-1000-scaled: $(od -An -tx1 m.pgm)"; fail=1; }
check ppm-maxval-15 0 "" "$cli" warp max15.pgm m8.pgm --h $id
# 15 7 0 of 15 are 255 119 0 of 255
[ "$(tail -c 3 m8.pgm | od -An -tu1 | tr -s ' ' | sed 's/^ //')" = "255 119 0" ] \
  && echo "ok ppm-maxval-15-scaled" || { echo "FAIL ppm-maxval-15-scaled: $(od -An -tu1 m8.pgm)"; fail=1; }
bad ppm-over-maxval 2 "a sample (16) exceeds the maxval 15" "$cli" warp over.pgm o.pgm --h $id
bad ppm-over-maxval-16 2 "a sample (1001) exceeds the maxval 1000" "$cli" warp over16.pgm o.pgm --h $id
bad ppm-maxval-0 2 "maxval must be a number from 1 to 65535" "$cli" warp maxval0.pgm o.pgm --h $id
bad ppm-maxval-70000 2 "maxval must be a number from 1 to 65535" "$cli" warp maxval70000.pgm o.pgm --h $id
bad ppm-nul-separator 2 "bad PGM/PPM header" "$cli" warp nul.pgm o.pgm --h $id
bad ppm-x-separator 2 "bad PGM/PPM header" "$cli" warp x.pgm o.pgm --h $id
bad ppm-comma-separator 2 "bad PGM/PPM header" "$cli" warp comma.pgm o.pgm --h $id
bad ppm-maxval-then-comment 2 "followed by one white-space character" "$cli" warp maxvalcomment.pgm o.pgm --h $id
check ppm-white-space-and-comments 0 "" "$cli" warp spaces.pgm s.pgm --h $id
[ "$(tail -c 2 s.pgm | od -An -tu1 | tr -s ' ' | sed 's/^ //')" = "1 2" ] \
  && echo "ok ppm-white-space-samples" || { echo "FAIL ppm-white-space-samples"; fail=1; }
bad ppm-plain 2 "plain (text) PGM/PPM file (P2, P3) is not read" "$cli" warp plain.pgm o.pgm --h $id
bad not-a-picture 2 "not a PNG, JPEG, or binary PGM or PPM (P5, P6) file" "$cli" warp text.txt o.pgm --h $id
bad empty-file 2 "an empty file" "$cli" warp empty.pgm o.pgm --h $id
bad directory 2 "is a directory" "$cli" warp . o.pgm --h $id

# ---- PNG ----------------------------------------------------------------
bad png-huge 2 "more than the limit" "$cli" warp huge.png o.png --h $id
bad png-huge-raised 2 "which PNG cannot encode in the" "$cli" warp huge.png o.png --h $id --max-pixels 20000000000
bad png-short-data 2 "not a readable PNG file" "$cli" warp short.png o.png --h $id
bad png-crc 2 "not a readable PNG file" "$cli" warp crc.png o.png --h $id
head -c 80 plain.png > trunc.png
bad png-truncated 2 "truncated: the file ends early" "$cli" warp trunc.png o.png --h $id
nothing_left o.png png-truncated
# an interlaced PNG: the same pixels as the plain one, and not a word on stderr
"$cli" warp interlaced.png i.ppm --h $id >/dev/null 2>err.txt && "$cli" warp plain.png p.ppm --h $id >/dev/null \
  && cmp -s i.ppm p.ppm && [ ! -s err.txt ] && echo "ok png-interlaced" \
  || { echo "FAIL png-interlaced: $(cat err.txt)"; fail=1; }
bad png-wide 0 "wide.pgm: 1100000x1" "$cli" warp wide.png wide.pgm --h $id
check png-16-bit 0 "" "$cli" warp gray16.png g16.pgm --h $id
[ "$(tail -c 8 g16.pgm | od -An -tx1 | tr -d ' \n')" = "0100ffff00008000" ] && echo "ok png-16-bit-samples" \
  || { echo "FAIL png-16-bit-samples: $(od -An -tx1 g16.pgm)"; fail=1; }

# ---- JPEG ---------------------------------------------------------------
check jpeg-write 0 "q.jpg: 13x11" "$cli" warp plain.png q.jpg --h $id
check jpeg-read 0 "q.png: 13x11" "$cli" warp q.jpg q.png --h $id
check jpeg-gray 0 "" "$cli" warp max15.pgm g.jpg --h $id
check jpeg-gray-read 0 "" "$cli" warp g.jpg g.pgm --h $id
head -c 2 g.pgm | grep -q P5 && echo "ok jpeg-gray-is-gray" || { echo "FAIL jpeg-gray-is-gray"; fail=1; }
check jpeg-quality-low 0 "" "$cli" warp plain.png q10.jpg --h 4,0,0,0,4,0,0,0,1 --size 52x44 --quality 10
check jpeg-quality-high 0 "" "$cli" warp plain.png q100.jpg --h 4,0,0,0,4,0,0,0,1 --size 52x44 --quality 100
[ "$(wc -c < q10.jpg)" -lt "$(wc -c < q100.jpg)" ] && echo "ok jpeg-quality-size" || { echo "FAIL jpeg-quality-size"; fail=1; }
check jpeg-quality-0 2 "--quality '0': needs a whole number from 1 to 100" "$cli" warp plain.png o.jpg --h $id --quality 0
check jpeg-quality-101 2 "--quality '101'" "$cli" warp plain.png o.jpg --h $id --quality 101
bad jpeg-16-bit 2 "JPEG holds 8-bit samples" "$cli" warp max1000.pgm o.jpg --h $id
bad jpeg-alpha 2 "JPEG holds 1 or 3 channels (no alpha)" "$cli" warp rgba.png o.jpg --h $id
nothing_left o.jpg jpeg-alpha
head -c 300 q100.jpg > trunc.jpg
bad jpeg-truncated 2 "not a readable JPEG file (Premature end of JPEG file)" "$cli" warp trunc.jpg o.png --h $id
nothing_left o.png jpeg-truncated
python3 - <<'PY'
b = bytearray(open("q100.jpg", "rb").read())
sof = b.index(b"\xff\xc0")
c = bytearray(b)
c[sof + 4] = 0  # precision 0 bits
open("corrupt.jpg", "wb").write(bytes(c))
c = bytearray(b)
c[sof + 5:sof + 9] = b"\x3e\x80\x3e\x80"  # 16000 x 16000 in a kilobyte
open("huge.jpg", "wb").write(bytes(c))
c = bytearray(b)
del c[b.index(b"\xff\xda"):len(c) - 2]  # no scan at all: SOI ... EOI
open("noscan.jpg", "wb").write(bytes(c))
PY
bad jpeg-corrupt 2 "not a readable JPEG file" "$cli" warp corrupt.jpg o.png --h $id
bad jpeg-huge 2 "which JPEG cannot encode in the" "$cli" warp huge.jpg o.png --h $id
bad jpeg-no-scan 2 "not a readable JPEG file" "$cli" warp noscan.jpg o.png --h $id
# progressive and arithmetic-coded JPEG (tests/jpeg_writer.c, named by
# P2_JPEG_WRITER): read whole; truncated, an error; a progressive header of
# a huge size in a small file refused by the DC bound
if [ -n "$jw" ]; then
    for mode in baseline progressive arithmetic; do
        "$jw" $mode.jpg 40 24 3 $mode || { echo "FAIL jpeg_writer $mode"; fail=1; }
        check jpeg-$mode 0 "$mode.png: 40x24" "$cli" warp $mode.jpg $mode.png --h $id
        size=$(wc -c < $mode.jpg)
        head -c $((size * 2 / 3)) $mode.jpg > t-$mode.jpg
        bad jpeg-$mode-truncated 2 "not a readable JPEG file" "$cli" warp t-$mode.jpg o.png --h $id
    done
    "$jw" gray-p.jpg 16 16 1 progressive && check jpeg-progressive-gray 0 "gp.pgm: 16x16" "$cli" warp gray-p.jpg gp.pgm --h $id
    python3 - <<'PY'
b = bytearray(open("progressive.jpg", "rb").read())
sof = b.index(b"\xff\xc2")
b[sof + 5:sof + 9] = b"\x3e\x80\x3e\x80"  # 16000 x 16000
open("huge-p.jpg", "wb").write(bytes(b))
PY
    bad jpeg-progressive-huge 2 "which JPEG cannot encode in the" "$cli" warp huge-p.jpg o.png --h $id
    "$jw" cmyk.jpg 16 8 4 cmyk || { echo "FAIL jpeg_writer cmyk"; fail=1; }
    bad jpeg-cmyk 2 "cmyk.jpg: a CMYK JPEG is not read; convert it to RGB" "$cli" warp cmyk.jpg o.png --h $id
else
    echo "skip jpeg-progressive, jpeg-arithmetic: no P2_JPEG_WRITER"
fi

# EXIF orientation, each of the eight against the words of the EXIF
# standard ("the 0th row is the visual top, the 0th column the visual
# left", ...): a 32 x 16 picture whose 8 x 8 corner blocks are 0 (the start
# of row 0), 80 (its end), 160 (the start of the last row) and 240, read
# with each tag; the three corners must land where the words say
python3 - <<'PY'
rows = []
for y in range(16):
    r = bytearray([128] * 32)
    for x in range(32):
        if x < 8 and y < 8: r[x] = 0
        elif x >= 24 and y < 8: r[x] = 80
        elif x < 8 and y >= 8: r[x] = 160
        elif x >= 24 and y >= 8: r[x] = 240
    rows.append(bytes(r))
open("corners.pgm", "wb").write(b"P5\n32 16\n255\n" + b"".join(rows))
PY
"$cli" warp corners.pgm corners.jpg --h $id --quality 100 >/dev/null
python3 - <<'PY'
import struct
b = open("corners.jpg", "rb").read()
for o in range(1, 9):
    for order in (b"MM", b"II"):
        f = ">" if order == b"MM" else "<"
        # IFD0: two entries (an ImageDescription before the Orientation)
        ifd = struct.pack(f + "H", 2) + struct.pack(f + "HHII", 0x010e, 2, 4, 0x41424300) \
            + struct.pack(f + "HHIHH", 0x0112, 3, 1, o, 0) + b"\0\0\0\0"
        tiff = order + struct.pack(f + "HI", 42, 8) + ifd
        app1 = b"Exif\0\0" + tiff
        seg = b"\xff\xe1" + struct.pack(">H", len(app1) + 2) + app1
        open("exif%d%s.jpg" % (o, order.decode()), "wb").write(b[:2] + seg + b[2:])
PY
for o in 1 2 3 4 5 6 7 8; do
    for order in MM II; do
        "$cli" warp exif$o$order.jpg e$o$order.pgm --h $id >/dev/null 2>&1 || { echo "FAIL jpeg-exif-$o$order: exit $?"; fail=1; }
    done
done
python3 - <<'PY' && echo "ok jpeg-exif-orientations" || { echo "FAIL jpeg-exif-orientations"; fail=1; }
import sys
# (side of row 0, side of column 0), EXIF 2.3, tag 0x0112
words = {1: ("top", "left"), 2: ("top", "right"), 3: ("bottom", "right"), 4: ("bottom", "left"),
         5: ("left", "top"), 6: ("right", "top"), 7: ("right", "bottom"), 8: ("left", "bottom")}
opposite = {"top": "bottom", "bottom": "top", "left": "right", "right": "left"}
def corner(a, b, W, H):  # the displayed corner on sides a and b
    s = {a, b}
    return (W - 3 if "right" in s else 2, H - 3 if "bottom" in s else 2)
bad = []
for o, (r0, c0) in words.items():
    for order in ("MM", "II"):
        d = open("e%d%s.pgm" % (o, order), "rb").read()
        head = d.split(b"\n", 3)
        W, H = map(int, head[1].split())
        px = head[3]
        want_wh = (32, 16) if o <= 4 else (16, 32)
        if (W, H) != want_wh:
            bad.append("%d%s: %dx%d" % (o, order, W, H)); continue
        # stored (0,0) at rows0 x col0; the end of row 0 on row 0's side,
        # away from column 0's; the start of the last row on column 0's
        # side, away from row 0's
        for value, (a, b2) in ((0, (r0, c0)), (80, (r0, opposite[c0])), (160, (c0, opposite[r0]))):
            x, y = corner(a, b2, W, H)
            if abs(px[y * W + x] - value) > 12:
                bad.append("%d%s: %d at %s/%s is %d" % (o, order, value, a, b2, px[y * W + x]))
if bad:
    sys.exit("; ".join(bad))
PY

# ---- the writer: atomic, nothing left on failure --------------------------
ln -s /dev/full full.ppm
bad write-disk-full 1 "full.ppm: write failed: No space left on device" "$cli" warp plain.png full.ppm --h $id
ln -s /dev/full full.jpg
bad write-disk-full-jpeg 1 "write failed: No space left on device" "$cli" warp plain.png full.jpg --h $id
ln -s /dev/full full.png
bad write-disk-full-png 1 "write failed: No space left on device" "$cli" warp plain.png full.png --h $id
# a file-size limit (in blocks of 512 bytes) mid-write: exit 1, not a
# signal; no file, or the old one untouched
for ext in ppm png jpg; do
    (ulimit -f 4; exec "$cli" warp plain.png lim.$ext --h 8,0,0,0,8,0,0,0,1 --size 104x88 --quality 100) >out.txt 2>&1
    rc=$?
    [ "$rc" -eq 1 ] && grep -q "lim.$ext: write failed: File too large" out.txt && echo "ok write-ulimit-$ext" \
      || { echo "FAIL write-ulimit-$ext: exit $rc: $(cat out.txt)"; fail=1; }
    nothing_left lim.$ext write-ulimit-$ext
done
cp plain.png old.png
(ulimit -f 4; exec "$cli" warp plain.png old.png --h 8,0,0,0,8,0,0,0,1 --size 104x88) >/dev/null 2>&1
cmp -s old.png plain.png && [ "$(ls -a | grep -c '^old.png')" -eq 1 ] && echo "ok write-ulimit-old-file-kept" \
  || { echo "FAIL write-ulimit-old-file-kept"; fail=1; }
bad write-no-directory 1 "cannot create a file in its directory" "$cli" warp plain.png no/such/dir.png --h $id
# a symbolic link to a file: the file replaced, the link kept
cp plain.png target.png
ln -s target.png link.png
check write-through-link 0 "" "$cli" warp plain.png link.png --h 2,0,0,0,2,0,0,0,1
[ -L link.png ] && ! cmp -s target.png plain.png && echo "ok write-link-kept" || { echo "FAIL write-link-kept"; fail=1; }
# the mode: a new file's is 0666 less the umask, a replaced file's is kept
(umask 027; "$cli" warp plain.png mode.png --h $id >/dev/null)
[ "$(stat -c %a mode.png)" = 640 ] && echo "ok write-mode-new" || { echo "FAIL write-mode-new: $(stat -c %a mode.png)"; fail=1; }
chmod 604 mode.png
"$cli" warp plain.png mode.png --h $id >/dev/null
[ "$(stat -c %a mode.png)" = 604 ] && echo "ok write-mode-kept" || { echo "FAIL write-mode-kept: $(stat -c %a mode.png)"; fail=1; }

# a signal mid-write removes the temporary file (a big PNG, so that the
# write can be caught; when it cannot, the case says so and is not counted)
"$cli" warp plain.png sig.png --h 300,0,0,0,300,0,0,0,1 --size 3900x3300 --interp nearest >/dev/null 2>&1 &
pid=$!
k=0
while [ $k -lt 400 ] && ! ls -a | grep -q '^sig.png.p2geom-'; do sleep 0.01; k=$((k + 1)); done
if ls -a | grep -q '^sig.png.p2geom-'; then
    kill -TERM $pid
    wait $pid
    rc=$?
    [ "$rc" -eq 143 ] && ! ls -a | grep -q '^sig.png' && echo "ok write-sigterm-cleanup" \
      || { echo "FAIL write-sigterm-cleanup: exit $rc, $(ls -a | grep '^sig.png')"; fail=1; }
else
    wait $pid
    echo "skip write-sigterm-cleanup: the write was not seen in progress"
fi
# an input from a pipe: read whole first, its size known
cat q100.jpg | "$cli" warp /dev/stdin pipe.png --h $id >out.txt 2>&1 && grep -q "pipe.png: 52x44" out.txt \
  && echo "ok read-pipe-jpeg" || { echo "FAIL read-pipe-jpeg: $(cat out.txt)"; fail=1; }
cat trunc.ppm | "$cli" warp /dev/stdin pipe.ppm --h $id >out.txt 2>&1
[ $? -eq 2 ] && grep -q "truncated: the header declares 2x2 pixels, 12 bytes of samples, but the file holds 11 bytes" out.txt \
  && echo "ok read-pipe-truncated" || { echo "FAIL read-pipe-truncated: $(cat out.txt)"; fail=1; }
: | "$cli" warp /dev/stdin pipe.ppm --h $id >out.txt 2>&1
[ $? -eq 2 ] && grep -q "an empty file" out.txt && echo "ok read-pipe-empty" || { echo "FAIL read-pipe-empty: $(cat out.txt)"; fail=1; }
head -c 68000000 /dev/zero | "$cli" warp /dev/stdin pipe.ppm --h $id --max-pixels 1 >out.txt 2>&1
[ $? -eq 2 ] && grep -q "more than 67108872 bytes" out.txt && echo "ok read-pipe-limit" \
  || { echo "FAIL read-pipe-limit: $(cat out.txt)"; fail=1; }
# the output's name is checked before the input is read
check write-name-first 2 "o.tif: the name must end in .png, .jpg, .jpeg, .pgm, .ppm or .pnm" "$cli" warp none.png o.tif --h $id

# ---- options: --size and --max-pixels, --border and --fill ----------------
check size-over-limit 2 "--size: 100000x100000 is more pixels than the limit of 268435456 (--max-pixels raises it)" \
  "$cli" warp plain.png o.png --h $id --size 100000x100000
nothing_left o.png size-over-limit
check rectify-size-over-limit 2 "100000x100000 is more pixels than the limit" \
  "$cli" rectify plain.png o.png --corners 0,0,12,0,12,10,0,10 --size 100000x100000
bad max-pixels-low 2 "13x11 pixels, more than the limit of 100" "$cli" warp plain.png o.png --h $id --max-pixels 100
check max-pixels-output 2 "--size: 20x20 is more pixels than the limit of 143" "$cli" warp plain.png o.png --h $id --max-pixels 143 --size 20x20
check max-pixels-exact 0 "" "$cli" warp plain.png mpe.png --h $id --max-pixels 143
for v in 0 -1 " 5" 1.5 abc; do
    check "max-pixels-bad-'$v'" 2 "--max-pixels '$v': needs a whole number" "$cli" warp plain.png x.png --h $id --max-pixels "$v"
done
# a translation by 2 to the right: the two left columns show the border
check fill-gray 0 "" "$cli" warp max15.pgm f.pgm --h 1,0,2,0,1,0,0,0,1 --interp nearest --fill 9
[ "$(tail -c 3 f.pgm | od -An -tu1 | tr -s ' ' | sed 's/^ //')" = "9 9 255" ] && echo "ok fill-gray-pixels" \
  || { echo "FAIL fill-gray-pixels: $(od -An -tu1 f.pgm)"; fail=1; }
check fill-rgb 0 "" "$cli" warp plain.png f.ppm --h 1,0,2,0,1,0,0,0,1 --interp nearest --fill "1 2 3"
[ "$(head -c 19 f.ppm | tail -c 6 | od -An -tu1 | tr -s ' ' | sed 's/^ //')" = "1 2 3 1 2 3" ] && echo "ok fill-rgb-pixels" \
  || { echo "FAIL fill-rgb-pixels: $(od -An -tu1 f.ppm | head -n 2)"; fail=1; }
check border-replicate 0 "" "$cli" warp max15.pgm r.pgm --h 1,0,2,0,1,0,0,0,1 --interp nearest --border replicate
[ "$(tail -c 3 r.pgm | od -An -tu1 | tr -s ' ' | sed 's/^ //')" = "255 255 255" ] && echo "ok border-replicate-pixels" \
  || { echo "FAIL border-replicate-pixels: $(od -An -tu1 r.pgm)"; fail=1; }
check border-transparent 0 "" "$cli" warp max15.pgm t.pgm --h 1,0,2,0,1,0,0,0,1 --interp nearest --border transparent
[ "$(tail -c 3 t.pgm | od -An -tu1 | tr -s ' ' | sed 's/^ //')" = "0 0 255" ] && echo "ok border-transparent-pixels" \
  || { echo "FAIL border-transparent-pixels: $(od -An -tu1 t.pgm)"; fail=1; }
check border-bad 2 "unknown value 'wrap' for --border; one of: constant replicate transparent" "$cli" warp plain.png o.png --h $id --border wrap
check fill-with-replicate 2 "--fill applies to --border constant only" "$cli" warp plain.png o.png --h $id --border replicate --fill 3
bad fill-count 2 "--fill '1,2': 2 values, but the picture has 3 channels" "$cli" warp plain.png o.png --h $id --fill 1,2
bad fill-count-gray 2 "--fill '1,2,3': 3 values, but the picture has 1 channel" "$cli" warp max15.pgm o.pgm --h $id --fill 1,2,3
bad fill-range 2 "--fill '256': 256 is not a sample of the picture (0 to 255)" "$cli" warp plain.png o.png --h $id --fill 256
check fill-range-16 0 "" "$cli" warp max1000.pgm o16.pgm --h $id --fill 65535
check fill-negative 2 "is not a sample of the picture" "$cli" warp plain.png o.png --h $id --fill -1
check fill-nan 2 "--fill 'nan': needs 1 to 4 finite numbers" "$cli" warp plain.png o.png --h $id --fill nan
check fill-five 2 "needs 1 to 4 finite numbers" "$cli" warp plain.png o.png --h $id --fill 1,2,3,4,5
check rectify-fill 0 "" "$cli" rectify plain.png rf.png --corners 0,0,12,0,12,10,0,10 --fill 1,2,3 --border constant
# corners: commas, spaces, or pairs
check corners-commas 0 "c1.ppm: 455x340" "$cli" rectify plain.png c1.ppm --corners 118,52,566,118,548,402,92,446 --interp nearest
check corners-spaces 0 "c2.ppm: 455x340" "$cli" rectify plain.png c2.ppm --corners "118 52 566 118 548 402 92 446" --interp nearest
check corners-pairs 0 "c3.ppm: 455x340" "$cli" rectify plain.png c3.ppm --corners "118,52 566,118 548,402 92,446" --interp nearest
cmp -s c1.ppm c2.ppm && cmp -s c1.ppm c3.ppm && echo "ok corners-same" || { echo "FAIL corners-same"; fail=1; }
# a library error in the user's words, with the library's
bad rectify-crossing-words 1 "--corners: not the corners of a convex quadrilateral, in order (degenerate" \
  "$cli" rectify plain.png o.png --corners 118,52,566,118,92,446,548,402
bad warp-singular-words 1 "H is singular: it has no inverse" "$cli" warp plain.png o.png --h 1,2,3,2,4,6,0,0,1
nothing_left o.png warp-singular
exit $fail
