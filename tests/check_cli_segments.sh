#!/bin/sh
# p2geom segments: text, JSON and drawing on the demo's photograph, pictures
# with no edge, exit statuses, errors.
set -u
cli=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

. "$(dirname "$0")/cli_check.sh"

"$cli" demo --image "$tmp" > /dev/null 2>&1
photo=$(ls "$tmp"/photo.* | head -n 1)
ext=${photo##*.}

# text: six numbers a line, at least the facade's outline and windows
"$cli" segments "$photo" > "$tmp/seg.txt"
lines=$(wc -l < "$tmp/seg.txt")
fields=$(awk 'NF != 6 { bad++ } END { print bad + 0 }' "$tmp/seg.txt")
[ "$lines" -ge 40 ] && [ "$fields" -eq 0 ] && echo "ok segments-text ($lines)" \
  || { echo "FAIL segments-text: $lines lines, $fields not of 6 numbers"; fail=1; }
# JSON: the same count
check segments-json 0 "\"count\": $lines," "$cli" segments "$photo" --json
# the drawing: a picture of the photograph's size, the count, and the
# facade's two families and the ground's at least
check segments-draw 0 "$tmp/d.$ext: $lines segments, " "$cli" segments "$photo" --draw "$tmp/d.$ext"
nvp=$("$cli" segments "$photo" --draw "$tmp/d.$ext" | sed 's/.*segments, \([0-9]*\) vanishing.*/\1/')
[ "$nvp" -ge 2 ] && echo "ok segments-draw-families ($nvp)" || { echo "FAIL segments-draw-families: $nvp"; fail=1; }
[ -s "$tmp/d.$ext" ] && echo "ok segments-draw-file" || { echo "FAIL segments-draw-file"; fail=1; }
# a flat grey picture: no segment, an empty list
printf 'P5\n32 24\n255\n' > "$tmp/flat.pgm"
head -c 768 /dev/zero | tr '\000' '\200' >> "$tmp/flat.pgm"
check segments-flat 0 "\"count\": 0," "$cli" segments "$tmp/flat.pgm" --json
# full resolution, a stricter threshold: fewer segments
strict=$("$cli" segments "$photo" --log-eps 10 | wc -l)
[ "$strict" -lt "$lines" ] && echo "ok segments-log-eps" || { echo "FAIL segments-log-eps: $strict"; fail=1; }
check segments-scale 0 "" "$cli" segments "$photo" --scale 1

# errors: usage 2
check segments-missing 2 "cannot open" "$cli" segments "$tmp/none.pgm"
check segments-no-input 2 "" "$cli" segments
check segments-bad-scale 2 "--scale" "$cli" segments "$photo" --scale 1.5
check segments-zero-scale 2 "--scale" "$cli" segments "$photo" --scale 0
check segments-bad-draw 2 "must end in" "$cli" segments "$photo" --draw "$tmp/x.tif"
exit $fail
