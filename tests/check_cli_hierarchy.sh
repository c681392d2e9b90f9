#!/bin/sh
# p2geom classify and p2geom decompose: output, exit statuses, stdin.
set -u
cli=$1
fail=0

check_whole_line=1
. "$(dirname "$0")/cli_check.sh"

ex="1.707 0.586 1.0 2.707 8.242 2.0 1.0 2.0 1.0"

# HZ table 2.1, one of each class, negative scale included
check euclidean 0 "class: euclidean" "$cli" classify 0 -1 3 1 0 4 0 0 1
check euclidean-negative 0 "orientation: preserving" "$cli" classify 0 1 -3 -1 0 -4 0 0 -1
check isometry 0 "class: isometry" "$cli" classify -1 0 0 0 1 0 0 0 1
check isometry-orientation 0 "orientation: reversing" "$cli" classify -1 0 0 0 1 0 0 0 1
check similarity 0 "dof: 4" "$cli" classify 2 0 0 0 2 0 0 0 1
check similarity-invariants 0 \
  "invariants: concurrency collinearity order-of-contact cross-ratio parallelism area-ratio parallel-length-ratio centroid line-at-infinity length-ratio angle circular-points" \
  "$cli" classify 2 0 0 0 2 0 0 0 1
check affine 0 "class: affine" "$cli" classify 1 1 0 0 1 0 0 0 1
check projective 0 "orientation: undefined" "$cli" classify $ex
check projective-dof 0 "dof: 8" "$cli" classify $ex
# the tolerance: 1e-6 off a similarity
check tol-tight 0 "class: affine" "$cli" classify --tol 1e-9 1.000001 0 0 0 1 0 0 0 1
check tol-loose 0 "class: similarity" "$cli" classify --tol 1e-3 2.000002 0 0 0 2 0 0 0 1
check tol-looser 0 "class: euclidean" "$cli" classify --tol 1e-3 1.000001 0 0 0 1 0 0 0 1

# HZ example 2.15
check sap-hs 0 "HS: 1.414 -1.414 1; 1.414 1.414 2; 0 0 1" "$cli" decompose $ex
check sap-ha 0 "HA: 0.5 1 0; 0 2 0; 0 0 1" "$cli" decompose $ex
check sap-hp 0 "HP: 1 0 0; 0 1 0; 1 2 1" "$cli" decompose --order SAP $ex
check sap-theta 0 "theta: 0.7853981634 (45 degrees)" "$cli" decompose $ex
check sap-class 0 "class: projective" "$cli" decompose $ex
check pas 0 "HP: 1 0 0; 0 1 0; 0.2265518804 0.2265518804 1" "$cli" decompose --order PAS $ex
check affine-parts 0 "affine: theta 0 phi 1.570796327 lambda1 3 lambda2 2" \
  "$cli" decompose 2 0 5 0 3 6 0 0 1

# stdin, commas and newlines
check stdin 0 "K: 0.5 1; 0 2" sh -c "printf '1.707, 0.586, 1.0\n2.707, 8.242, 2.0\n1.0, 2.0, 1.0\n' | '$cli' decompose"
check stdin-classify 0 "class: similarity" sh -c "echo '0 -2 1 2 0 1 0 0 1' | '$cli' classify"

# failures: 1 for the library's refusals, 2 for usage
check singular 1 "p2geom classify: H is singular to the tolerance: no homography (degenerate configuration)" "$cli" classify 1 2 3 2 4 6 1 0 1
check nan 2 "p2geom classify: argument 'nan' is not a finite number" "$cli" classify 1 0 0 0 1 0 0 0 nan
check h33-zero 1 "p2geom decompose: H is singular, or h33 is 0, to the tolerance: no SAP decomposition (--order PAS may have one) (degenerate configuration)" "$cli" decompose 1 0 0 0 1 1 0 1 0
check h33-zero-pas 0 "scale: -1" "$cli" decompose --order PAS 1 0 0 0 1 1 0 1 0
check eight 2 "" "$cli" classify 1 2 3 4 5 6 7 8
check ten 2 "" "$cli" classify 1 0 0 0 1 0 0 0 1 0
check word 2 "" "$cli" classify 1 0 0 0 one 0 0 0 1
check bad-tol 2 "" "$cli" classify --tol
check negative-tol 1 "p2geom classify: p2_classify: A pointer is NULL, tol is negative, NaN or infinite, or cls is not a class. (invalid argument (NULL pointer, size or option))" \
  "$cli" classify --tol -1 1 0 0 0 1 0 0 0 1
check bad-order 2 "" "$cli" decompose --order ASP $ex
check empty-stdin 2 "" sh -c "'$cli' classify < /dev/null"

exit $fail
