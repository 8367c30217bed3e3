#!/bin/sh
# make fuzz: builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan) in $FUZZ_BUILD and
# runs each for $FUZZ_TIME seconds from a seed corpus made of the shipped files. Exit status 1
# when a target finds a crash; its reproducer is in $FUZZ_BUILD/findings/ (docs/reliability.md
# says how to replay it). $FUZZ_BUILD is the build of `make test-sanitize` (build-sanitize/,
# configured with the same options, $SAN_CMAKE), so the one instrumented build of the libraries
# serves both.
set -eu
cd "$(dirname "$0")/.."
B=${FUZZ_BUILD:-build-sanitize}
T=${FUZZ_TIME:-60}
J=${JOBS:-2}
SAN_CMAKE=${SAN_CMAKE:--DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
-DCMAKE_CXX_COMPILER=clang++ -DVSIM_SANITIZE=ON -DVSIM_FUZZ=ON -DVSIM_BUILD_BENCH=OFF}
# shellcheck disable=SC2086  # SAN_CMAKE is a list of options
cmake -S . -B "$B" $SAN_CMAKE > "$B.configure.log" 2>&1 || { cat "$B.configure.log"; exit 1; }
cmake --build "$B" -j "$J" --target fuzz_targets

# Seeds: the shipped files of each kind (copied, so the corpus can grow beside them).
seed() {  # seed TARGET FILES...
  d="$B/corpus/$1"
  shift
  mkdir -p "$d"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$d/seed_$(echo "$f" | tr '/' '_')"; done
}
seed fuzz_scenario scenarios/files/*.yaml scenarios/passivity/*.yaml bench/scenarios/*.yaml
seed fuzz_controller controllers/thesis/*.yaml controllers/designed/*.yaml
seed fuzz_tir tyres/data/*.tir tests/tyres/data/*.tir
seed fuzz_urdf vehicles/models/*.urdf
mkdir -p "$B/corpus/fuzz_expression"
# The expressions of the shipped models, one per seed.
grep -oh '\${[^}]*}' vehicles/models/*.urdf | sort -u | sed 's/^\${//; s/}$//' |
  awk -v d="$B/corpus/fuzz_expression" '{ f = d "/seed_" NR; print > f; close(f) }'

mkdir -p "$B/findings"
status=0
for t in fuzz_expression fuzz_scenario fuzz_controller fuzz_tir fuzz_urdf; do
  echo "fuzz: $t for ${T} s"
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$B/fuzz/$t" -max_total_time="$T" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$B/findings/$t-" "$B/corpus/$t" \
    > "$B/findings/$t.log" 2>&1; then
    echo "fuzz: $t FOUND A CRASH; reproducer(s):"
    ls "$B/findings/$t-"* 2>/dev/null || true
    tail -n 40 "$B/findings/$t.log"
    status=1
  else
    grep -E '^stat::number_of_executed_units|^Done' "$B/findings/$t.log" || true
  fi
done
exit $status
