#!/bin/sh
# run_budget.sh FUZZER CORPUS SECONDS [OUTDIR]
#
# Runs the libFuzzer target once per function of its table, SECONDS each,
# starting from CORPUS/<function>/ (the committed seeds); new inputs go to
# OUTDIR/corpus/<function>/ and crashes to OUTDIR/<function>-crash-*.
# Prints one line per function (executions, new inputs, finding) and a
# total; exits 1 when any function has a finding.
#
# With P2FUZZ_RUNS=N set, each function runs exactly N inputs from the
# seed P2FUZZ_SEED (default 1), and SECONDS is only a cap per function: the
# same tree then makes the same inputs on every machine, so that a CI
# result is reproducible.  A function stopped by the cap before N runs is
# marked "capped" (its inputs then depend on the machine's speed).  A long
# campaign leaves P2FUZZ_RUNS unset.
set -u
fuzzer=$1 corpus=$2 seconds=$3 out=${4:-$(mktemp -d)}
mkdir -p "$out/corpus"
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
total=0 findings=0 funcs=0
for f in $(P2FUZZ_LIST=1 "$fuzzer"); do
    mkdir -p "$out/corpus/$f"
    seeds=
    [ -d "$corpus/$f" ] && seeds=$corpus/$f
    if [ -n "${P2FUZZ_RUNS:-}" ]; then
        budget="-runs=$P2FUZZ_RUNS -seed=${P2FUZZ_SEED:-1} -max_total_time=$seconds"
    else
        budget="-max_total_time=$seconds"
    fi
    # shellcheck disable=SC2086
    P2FUZZ_FUNC=$f "$fuzzer" $budget -timeout=5 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$out/$f-" "$out/corpus/$f" $seeds \
        >"$out/$f.log" 2>&1
    rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$f.log" | tail -n 1)
    execs=${execs:-0}
    total=$((total + execs)) funcs=$((funcs + 1))
    if [ $rc -ne 0 ]; then
        findings=$((findings + 1))
        why=$(grep -m 1 -E 'p2fuzz:|runtime error|ERROR: (AddressSanitizer|libFuzzer)' "$out/$f.log")
        echo "$f: $execs executions: FINDING: $why"
    else
        capped=
        [ -n "${P2FUZZ_RUNS:-}" ] && [ "$execs" -lt "$P2FUZZ_RUNS" ] && capped=" (capped at $seconds s)"
        echo "$f: $execs executions$capped"
    fi
done
echo "fuzz: $funcs functions, $total executions, $findings with a finding ($seconds s each)"
[ "$findings" -eq 0 ]
