#!/bin/sh
# Long runs keep memory flat (issue 18, part 8; docs/reliability.md). `make bench-memory`.
#
# For one shipped scenario of every kind (passive, LTI controller, C plug-in with its compare
# twin, sampled plug-in, ISO 8608 road with ride metrics, road event, full car with tyres, loop
# closures, Magic Formula tyre) runs `vsim run` at the scenario's own duration and at LONG times
# it (default 4: at 10 the 300 s road run takes more than solver.max_steps), everything else
# as shipped but the video (render: left out), and reads the
# maximum resident set size of each run (GNU time, %M). Memory is flat when the long run's is
# within max(10 %, 4 MB) of the short run's; exit status 1 when it is not.
#
#   bench/memory.sh [VSIM] (default build/bin/vsim); LONG=20 bench/memory.sh
set -eu
cd "$(dirname "$0")/.."
VSIM=${1:-build/bin/vsim}
LONG=${LONG:-4}
KINDS="passive_quarter_car:quarter_car_load_step
LTI_controller:quarter_car_hinf_load_step
C_plug-in_and_compare_twin:quarter_car_plugin
sampled_plug-in:quarter_car_plugin_sampled
ISO_8608_road_and_ride_metrics:quarter_car_ride_iso_c
road_event_(speed_bump):half_car_speed_bump
full_car_with_tyres:full_car_accel_brake
loop_closures_(double_wishbone):double_wishbone_full_road_step
Magic_Formula_tyre:trailing_arm_fig3_2_mf"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/vsim_memory_XXXXXX")
trap 'rm -rf "$tmp"; rm -f scenarios/files/.memory_*.yaml' EXIT INT TERM
rss() {  # rss SCENARIO OUT: max RSS (KB) of vsim run
  /usr/bin/time -f %M -o "$tmp/rss" "$VSIM" run "$1" --out "$2" > /dev/null 2> "$tmp/err" ||
    { echo "bench/memory.sh: vsim run $1 failed:" >&2; cat "$tmp/err" >&2; exit 1; }
  tail -n 1 "$tmp/rss"
}
echo "max RSS of vsim run at the scenario's duration (1x) and ${LONG}x (render: left out)"
printf '%-34s %-32s %8s %8s %8s %6s %8s\n' kind scenario "1x s" "1x MB" "${LONG}x MB" ratio "${LONG}x s"
flat=1
for k in $KINDS; do
  kind=$(echo "${k%%:*}" | tr _ ' ')
  name=${k#*:}
  src=scenarios/files/$name.yaml
  d=$(sed -n 's/^duration: *\([0-9.eE+-]*\).*/\1/p' "$src")
  for f in 1 "$LONG"; do
    # Beside the original, so that its relative paths hold; the top-level render: block out.
    awk -v dur="$(awk -v d="$d" -v f="$f" 'BEGIN { print d * f }')" '
      /^render:/ { skip = 1; next }
      skip && /^[^ #]/ { skip = 0 }
      skip { next }
      /^duration:/ { print "duration: " dur; next }
      { print }' "$src" > "scenarios/files/.memory_${name}_$f.yaml"
  done
  t0=$(date +%s.%N)
  a=$(rss "scenarios/files/.memory_${name}_1.yaml" "$tmp/out1")
  t1=$(date +%s.%N)
  b=$(rss "scenarios/files/.memory_${name}_$LONG.yaml" "$tmp/out2")
  t2=$(date +%s.%N)
  ok=$(awk -v a="$a" -v b="$b" 'BEGIN { print (b <= 1.1 * a || b <= a + 4096) ? 1 : 0 }')
  [ "$ok" = 1 ] || flat=0
  awk -v k="$kind" -v n="$name" -v a="$a" -v b="$b" -v t0="$t0" -v t1="$t1" -v t2="$t2" -v ok="$ok" \
    'BEGIN { printf "%-34s %-32s %8.1f %8.1f %8.1f %6.2f %8.1f%s\n", k, n, t1 - t0, a / 1024,
             b / 1024, b / a, t2 - t1, ok ? "" : "  NOT FLAT" }'
  rm -rf "$tmp/out1" "$tmp/out2"
done
if [ "$flat" = 1 ]; then echo "memory flat"; else echo "memory grows with the run length"; exit 1; fi
