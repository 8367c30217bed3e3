#!/usr/bin/env bash
# The README's tour runs as written (issue 19): the commands of the ```sh block under
# "## A tour" in README.md, in order, in a scratch copy of the source tree whose build/bin is
# this build's. A command that fails stops the test, naming its README line.
#
# usage: readme_tour.sh SOURCE_DIR BINARY_DIR
set -u
src=$1
bin=$2
scratch=$bin/readme-tour
readme=$src/README.md

# The tour: the lines of the first ```sh block after "## A tour", with their line numbers.
mapfile -t tour < <(awk '/^## A tour/ {in_tour = 1; next}
                        in_tour && /^```sh/ {in_block = 1; next}
                        in_block && /^```/ {exit}
                        in_block {print NR ":" $0}' "$readme")
if [ "${#tour[@]}" -lt 10 ]; then
  echo "readme_tour: found ${#tour[@]} lines under '## A tour' in $readme (expected the tour)" >&2
  exit 1
fi

# A fresh copy of what a clone has (no build tree, no runs), with build/bin from this build.
rm -rf "$scratch"
mkdir -p "$scratch/build"
(cd "$src" && tar --exclude=./build --exclude='./build-*' --exclude=./runs --exclude=./.git \
   -cf - .) | (cd "$scratch" && tar -xf -)
ln -s "$bin/bin" "$scratch/build/bin"
ln -s "$bin/lib" "$scratch/build/lib"

cd "$scratch" || exit 1
export TMPDIR=$scratch/tmp
mkdir -p "$TMPDIR"
script=$scratch/tour.sh
: >"$script"
for entry in "${tour[@]}"; do
  line=${entry%%:*}
  cmd=${entry#*:}
  [ -z "${cmd// /}" ] && continue
  # Each command: echoed, run, timed; a failure names the README line. Outputs under /tmp
  # (e.g. --out /tmp/stiff) go to the scratch folder.
  cmd=${cmd//\/tmp\//$TMPDIR/}
  printf 'echo "README.md:%s: %s"\n' "$line" "${cmd//\"/\\\"}" >>"$script"
  # The command on a line of its own: a trailing '# comment' ends there.
  printf 't0=$(date +%%s%%N)\n{\n%s\n} >"$TMPDIR/out.txt" 2>&1 || { rc=$?; cat "$TMPDIR/out.txt"; echo "readme_tour: README.md:%s failed (exit $rc)" >&2; exit 1; }\n' \
    "$cmd" "$line" >>"$script"
  printf 'echo "  $(( ($(date +%%s%%N) - t0) / 1000000 )) ms"\n' >>"$script"
done
bash "$script"
rc=$?
[ $rc -eq 0 ] && echo "readme_tour: all ${#tour[@]} lines of the tour ran"
exit $rc
