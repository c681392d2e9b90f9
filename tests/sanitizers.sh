#!/bin/sh
# sanitizers.sh [FUZZ_SECONDS]  (run from the source root; .ci/run calls it)
#
# The hardening checks, each in a build directory of its own, each timed:
#   1. ASan + UBSan (gcc): the CUnit suites, the fuzz-corpus replay, the
#      thread check, the CLI checks (corrupt, truncated and huge-declared
#      pictures, seeded mutants of them, a full disk, ulimit -f, long
#      fields, a negative seed: the leak checker on) and the pytest suite (the interpreter gets the
#      sanitizer runtimes preloaded; a failed allocation returns NULL, as
#      the ENOMEM tests need);
#   2. libFuzzer + ASan + UBSan (clang): every function of the fuzz table,
#      from the committed corpus, P2FUZZ_RUNS inputs each (default 10000)
#      from the seed P2FUZZ_SEED (default 1), at most FUZZ_SECONDS each
#      (default 60): the same inputs on every machine; any finding fails;
#   3. TSan (clang): tests/thread_check, 16 threads on shared inputs, bit for
#      bit against one thread, with the reference LAPACK (no OpenBLAS
#      threads of its own);
#   4. valgrind on the CUnit runner of the ordinary build (build/, made by
#      the README's commands before this runs), and on every run of the CLI
#      on a corrupt or refused picture (tests/check_cli_files.sh): no error,
#      no leak.
# Any finding fails the script.  Needs gcc, clang, libclang-rt-14-dev,
# valgrind.
set -eu
fuzz_seconds=${1:-60}
export P2FUZZ_RUNS=${P2FUZZ_RUNS:-10000} P2FUZZ_SEED=${P2FUZZ_SEED:-1}
jobs=${JOBS:-2}
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
stage() { printf '== %s\n' "$1"; t0=$(date +%s); }
took() { printf '== %s: %ss\n' "$1" $(( $(date +%s) - t0 )); }

stage "asan+ubsan (gcc): CUnit, corpus replay, CLI, pytest"
rm -rf build-asan
CC=gcc meson setup build-asan -Db_sanitize=address,undefined -Db_lundef=false \
    -Dpython=enabled -Dopencv_bench=disabled >/dev/null
ninja -C build-asan -j "$jobs" >/dev/null
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 meson test -C build-asan --suite cunit --suite fuzz \
    --suite threads --suite cli --print-errorlogs -q
asan_rt="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)"
LD_PRELOAD=$asan_rt ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0:allocator_may_return_null=1 \
    meson test -C build-asan --suite python --print-errorlogs -q
took "asan+ubsan"

stage "libFuzzer (clang, asan+ubsan): every function, $P2FUZZ_RUNS runs each from seed $P2FUZZ_SEED"
rm -rf build-fuzz
CC=clang meson setup build-fuzz -Dfuzz=enabled -Db_sanitize=address,undefined \
    -Db_lundef=false -Dpython=disabled -Dopencv_bench=disabled >/dev/null
ninja -C build-fuzz -j "$jobs" tests/fuzz/fuzz_p2geom >/dev/null
fuzz_out=$(mktemp -d)
# every finding fails the stage (tests/fuzz/README.md: how to reproduce one)
if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 sh tests/fuzz/run_budget.sh \
    build-fuzz/tests/fuzz/fuzz_p2geom tests/fuzz/corpus "$fuzz_seconds" "$fuzz_out" \
    >"$fuzz_out/summary.txt"; then
    grep -E 'FINDING|^fuzz:' "$fuzz_out/summary.txt"
    exit 1
fi
grep -E 'capped|^fuzz:' "$fuzz_out/summary.txt"
took "libFuzzer"

stage "tsan (clang): 16 threads against one"
rm -rf build-tsan
CC=clang meson setup build-tsan -Db_sanitize=thread -Db_lundef=false -Dpython=disabled \
    -Dopencv_bench=disabled >/dev/null
ninja -C build-tsan -j "$jobs" tests/thread_check >/dev/null
multiarch=$(gcc -print-multiarch)
LD_LIBRARY_PATH=/usr/lib/$multiarch/lapack:/usr/lib/$multiarch/blas \
    TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 build-tsan/tests/thread_check 16 10
took "tsan"

stage "valgrind: the CUnit runner"
# the ENOMEM tests ask malloc for absurd sizes on purpose: valgrind's
# "fishy argument" notes about them are not errors; anything else is
vg_log=$(mktemp)
valgrind -q --leak-check=full --errors-for-leak-kinds=definite --log-file="$vg_log" \
    build/tests/runner >/dev/null
if grep -E 'Invalid (read|write|free)|uninitialised|definitely lost|Mismatched' "$vg_log"; then
    exit 1
fi
# the CLI: every case of a corrupt, truncated or refused picture under
# valgrind (a leak or an error exits 99, which fails the case)
vg_cli=$(mktemp)
if ! P2_JPEG_WRITER=build/tests/jpeg_writer sh tests/check_cli_files.sh build/tools/p2geom \
    "valgrind -q --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=99" \
    >"$vg_cli" 2>&1; then
    grep -v '^ok ' "$vg_cli"
    exit 1
fi
echo "valgrind: $(grep -c '^ok ' "$vg_cli") CLI checks passed"
took "valgrind"
