#!/bin/sh
# A streamed trajectory whose write fails part way (issue 4, item 8; docs/cli.md "Outputs
# are whole or absent"): `trackline run` with the file size limit at 1000 blocks (at most
# 1 MB) and SIGXFSZ ignored, so write(2) fails with EFBIG, like a full disk, after the first
# buffers have gone out. Expects exit 74, a one-line message naming the file and the
# system's reason, the previous trajectory.csv untouched, no summary.json and no temporary.
#   streamed_write_error.sh EXE SCENARIO WORKDIR
set -u
exe=$1 scenario=$2 work=$3
rm -rf "$work"
mkdir -p "$work/out" || exit 1
printf 'old\n' > "$work/out/trajectory.csv"
fail() { echo "streamed_write_error: $*"; cat "$work/stderr"; exit 1; }

# A subshell, so the limit does not apply to the checks below.
(
  trap '' XFSZ
  ulimit -f 1000
  exec "$exe" run "$scenario" --set output.interval=0 --out "$work/out"
) > "$work/stdout" 2> "$work/stderr"
code=$?
[ "$code" -eq 74 ] || fail "exit $code, expected 74"
grep -q "^trackline: cannot write $work/out/trajectory.csv: writing temporary \.trajectory\.csv\.tmp\.[0-9]*: File too large\$" \
  "$work/stderr" || fail "no 'cannot write ... File too large' line on stderr"
[ "$(cat "$work/out/trajectory.csv")" = old ] || fail "the old trajectory.csv was replaced"
[ ! -e "$work/out/summary.json" ] || fail "summary.json was published"
leftover=$(ls -A "$work/out" | grep -v '^trajectory\.csv$')
[ -z "$leftover" ] || fail "left behind: $leftover"
echo "streamed_write_error: exit 74, old file kept, nothing left behind"
