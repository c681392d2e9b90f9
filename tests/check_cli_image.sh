#!/bin/sh
# p2geom rectify, warp and demo --image: pictures, exit statuses, errors.
set -u
cli=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

. "$(dirname "$0")/cli_check.sh"

# a 6 x 4 PPM and a 5 x 3 PGM written by hand
printf 'P6\n6 4\n255\n' > "$tmp/a.ppm"
i=0
while [ $i -lt 24 ]; do printf "\\$(printf %o $((i * 10 % 256)))\\$(printf %o $((i * 3 % 256)))\\$(printf %o $((255 - i)))" >> "$tmp/a.ppm"; i=$((i + 1)); done
printf 'P5\n# a comment\n5 3\n255\n' > "$tmp/g.pgm"
printf 'abcdefghijklmno' >> "$tmp/g.pgm"

# the identity and an integer translation are exact: the same bytes back
check warp-identity 0 "" "$cli" warp "$tmp/a.ppm" "$tmp/b.ppm" --h 1,0,0,0,1,0,0,0,1
cmp -s "$tmp/a.ppm" "$tmp/b.ppm" && echo "ok warp-identity-bytes" || { echo "FAIL warp-identity-bytes"; fail=1; }
check warp-gray 0 "" "$cli" warp "$tmp/g.pgm" "$tmp/g1.pgm" --h 1,0,0,0,1,0,0,0,1
check warp-gray-bicubic 0 "" "$cli" warp "$tmp/g.pgm" "$tmp/g2.pgm" --h 2,0,0,0,2,0,0,0,2 --interp bicubic
tail -c 15 "$tmp/g1.pgm" | grep -q abcdefghijklmno && cmp -s "$tmp/g1.pgm" "$tmp/g2.pgm" && echo "ok warp-scaled-identity-bytes" || { echo "FAIL warp-scaled-identity-bytes"; fail=1; }
check warp-size 0 "" "$cli" warp "$tmp/a.ppm" "$tmp/c.ppm" --h 1,0,1,0,1,0,0,0,1 --size 7x5
head -c 11 "$tmp/c.ppm" | grep -q "7 5" && echo "ok warp-size-header" || { echo "FAIL warp-size-header"; fail=1; }

# the demo's pictures, then the photograph rectified from the demo's corners
check demo-image 0 "wrote $tmp/" "$cli" demo --image "$tmp"
photo=$(ls "$tmp"/photo.* | head -n 1)
ext=${photo##*.}
check rectify 0 ": 455x340" "$cli" rectify "$photo" "$tmp/r.$ext" \
  --corners 118,52,566,118,548,402,92,446
check rectify-size 0 ": 240x180" "$cli" rectify "$photo" "$tmp/r2.$ext" \
  --corners 118,52,566,118,548,402,92,446 --size 240x180 --interp nearest
# one default interpolation in rectify and warp: bilinear
check rectify-bilinear 0 ": 455x340" "$cli" rectify "$photo" "$tmp/rb.$ext" \
  --corners 118,52,566,118,548,402,92,446 --interp bilinear
check rectify-bicubic 0 ": 455x340" "$cli" rectify "$photo" "$tmp/rc.$ext" \
  --corners 118,52,566,118,548,402,92,446 --interp bicubic
cmp -s "$tmp/r.$ext" "$tmp/rb.$ext" && ! cmp -s "$tmp/r.$ext" "$tmp/rc.$ext" \
  && echo "ok rectify-default-bilinear" || { echo "FAIL rectify-default-bilinear"; fail=1; }
# the true aspect from the photo's size: the demo's camera photo of the 4:3
# facade (its corners), against the mean sides; and with no corners at all
auto=$(ls "$tmp"/auto_photo.* | head -n 1)
check rectify-camera 0 "aspect: camera (focal 703" "$cli" rectify "$auto" "$tmp/c.$ext" \
  --corners 149.3,54.4,450.7,165.1,470.8,403.9,113.8,354.4
check rectify-camera-size 0 ": 351x263" "$cli" rectify "$auto" "$tmp/c.$ext" \
  --corners 149.3,54.4,450.7,165.1,470.8,403.9,113.8,354.4
check rectify-mean 0 ": 341x271" "$cli" rectify "$auto" "$tmp/c.$ext" \
  --corners 149.3,54.4,450.7,165.1,470.8,403.9,113.8,354.4 --aspect mean
check rectify-mean-fallback 0 "aspect: mean (the focal length is not recoverable" "$cli" rectify \
  "$photo" "$tmp/r.$ext" --corners 118,52,566,118,548,402,92,446
check rectify-auto 0 "level: metric (camera, focal 704" "$cli" rectify --auto "$auto" "$tmp/f.$ext"
check rectify-auto-json 0 '"level": "metric", "source": "camera"' "$cli" rectify --auto "$auto" \
  "$tmp/f.$ext" --json
check rectify-auto-size 0 ": 200x150" "$cli" rectify --auto "$auto" "$tmp/f2.$ext" --size 200x150
check rectify-auto-flat 1 "no two families" "$cli" rectify --auto "$tmp/a.ppm" "$tmp/x.ppm"
check rectify-auto-corners 2 "exclude each other" "$cli" rectify --auto "$auto" "$tmp/x.$ext" \
  --corners 118,52,566,118,548,402,92,446
check rectify-bad-aspect 2 "golden" "$cli" rectify "$auto" "$tmp/x.$ext" \
  --corners 118,52,566,118,548,402,92,446 --aspect golden

# errors: usage 2, a failed computation 1
check rectify-no-corners 2 "--corners is required" "$cli" rectify "$photo" "$tmp/x.$ext"
check rectify-7-numbers 2 "needs 8 numbers" "$cli" rectify "$photo" "$tmp/x.$ext" --corners 1,2,3,4,5,6,7
check rectify-nan 2 "needs 8 numbers" "$cli" rectify "$photo" "$tmp/x.$ext" --corners 1,2,3,4,5,6,7,nan
check rectify-crossing 1 "degenerate" "$cli" rectify "$photo" "$tmp/x.$ext" \
  --corners 118,52,566,118,92,446,548,402
check rectify-collinear 1 "degenerate" "$cli" rectify "$photo" "$tmp/x.$ext" --corners 0,0,1,0,2,0,0,5
check rectify-bad-size 2 "needs WxH" "$cli" rectify "$photo" "$tmp/x.$ext" --corners 118,52,566,118,548,402,92,446 --size 0x5
check warp-missing 2 "cannot open" "$cli" warp "$tmp/none.ppm" "$tmp/x.ppm" --h 1,0,0,0,1,0,0,0,1
check warp-singular 1 "degenerate" "$cli" warp "$tmp/a.ppm" "$tmp/x.ppm" --h 1,2,3,2,4,6,0,0,1
check warp-bad-name 2 "must end in" "$cli" warp "$tmp/a.ppm" "$tmp/x.tif" --h 1,0,0,0,1,0,0,0,1
check warp-bad-interp 2 "lanczos" "$cli" warp "$tmp/a.ppm" "$tmp/x.ppm" --h 1,0,0,0,1,0,0,0,1 --interp lanczos
printf 'P6\n6 4\n255\nabc' > "$tmp/short.ppm"
check warp-truncated 2 "truncated" "$cli" warp "$tmp/short.ppm" "$tmp/x.ppm" --h 1,0,0,0,1,0,0,0,1
check demo-bad 2 "--image needs a value" "$cli" demo --image
exit $fail
