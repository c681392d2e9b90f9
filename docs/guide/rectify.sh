#!/bin/sh
# HZ example 2.12 with the command-line program: the photograph, its four
# imaged corners (top-left, top-right, bottom-right, bottom-left), the
# frontal view; then the same in C and in Python, and all three compared.
#   sh rectify.sh P2GEOM RECTIFY_C PYTHON PHOTO.png OUTDIR
set -eu
p2geom=$1 rectify_c=$2 python=$3 photo=$4 out=$5
here=$(cd "$(dirname "$0")" && pwd)
corners=118,52,566,118,548,402,92,446

"$p2geom" rectify "$photo" "$out/frontal-cli.ppm" --corners "$corners" --interp bicubic
# the C and Python programs read PPM: an identity warp converts the PNG
"$p2geom" warp "$photo" "$out/photo.ppm" --h 1,0,0,0,1,0,0,0,1 --interp nearest
"$rectify_c" "$out/photo.ppm" "$out/frontal-c.ppm" "$corners"
"$python" "$here/rectify.py" "$out/photo.ppm" "$out/frontal-py.ppm" "$corners"
cmp "$out/frontal-cli.ppm" "$out/frontal-c.ppm"
cmp "$out/frontal-cli.ppm" "$out/frontal-py.ppm"
"$p2geom" rectify "$photo" "$out/frontal.png" --corners "$corners" --interp bicubic
echo "guide: the CLI, C and Python give the same frontal view"
