#!/bin/bash
# The GNU parallel recipe of docs/sweep.md ("On a cluster"), run locally: N shards of a sweep
# as N jobs of `parallel -j2`, joined by `trackline merge`, must equal the unsharded sweep
# byte for byte (every file but itae.gp, which names its own directory).
#   parallel_shards.sh PARALLEL EXE SPEC N WORK
set -euo pipefail
[ $# -eq 5 ] || { echo "usage: parallel_shards.sh PARALLEL EXE SPEC N WORK" >&2; exit 2; }
parallel=$1 exe=$2 spec=$3 n=$4 work=$5
fail() { echo "parallel_shards: FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"

# --halt now,fail=1: the first failed shard stops the others; --joblog records each exit.
"$parallel" --will-cite -j2 --halt now,fail=1 --joblog "$work/joblog" \
  "$exe" sweep "$spec" --jobs 1 --no-figures --shard {}/"$n" --out "$work/shard-{}" \
  ::: $(seq 0 $((n - 1))) > "$work/parallel.out" 2>&1 || { code=$?; cat "$work/parallel.out"; fail "parallel exited $code"; }
# The joblog: a header, then one line per job whose 7th column is its exit value.
[ "$(tail -n +2 "$work/joblog" | wc -l)" -eq "$n" ] || fail "the joblog lists $(tail -n +2 "$work/joblog" | wc -l) jobs, expected $n"
awk 'NR > 1 && $7 != 0 { bad = 1 } END { exit bad }' "$work/joblog" || fail "a shard exited non-zero: $(cat "$work/joblog")"

dirs=()
rows=0
for ((k = 0; k < n; ++k)); do
  d="$work/shard-$k"
  grep -q "\"shard\": $k," "$d/shard.json" || fail "$d/shard.json is not shard $k"
  grep -q "\"shards\": $n," "$d/shard.json" || fail "$d/shard.json is not one of $n shards"
  rows=$((rows + $(tail -n +2 "$d/cases.csv" | wc -l)))
  dirs+=("$d")
done
"$exe" merge "${dirs[@]}" --no-figures --out "$work/merged" > "$work/merge.out" 2>&1 || { code=$?; cat "$work/merge.out"; fail "merge exited $code"; }
"$exe" sweep "$spec" --jobs 2 --no-figures --out "$work/whole" > "$work/whole.out" 2>&1 || { code=$?; cat "$work/whole.out"; fail "the unsharded sweep exited $code"; }

[ "$rows" -eq "$(tail -n +2 "$work/whole/cases.csv" | wc -l)" ] || fail "the shards hold $rows rows, the unsharded run $(tail -n +2 "$work/whole/cases.csv" | wc -l)"
[ "$(cd "$work/merged" && ls | sort | xargs)" = "$(cd "$work/whole" && ls | sort | xargs)" ] ||
  fail "merged holds $(ls "$work/merged" | xargs), the unsharded run $(ls "$work/whole" | xargs)"
compared=()
for f in $(cd "$work/whole" && ls); do
  # itae.gp names its own directory; manifest.json records the command line and the times.
  [ "$f" = itae.gp ] || [ "$f" = manifest.json ] && continue
  cmp "$work/merged/$f" "$work/whole/$f" || fail "merged $f differs from the unsharded sweep's"
  compared+=("$f")
done
[ ${#compared[@]} -ge 4 ] || fail "only ${compared[*]} compared; expected cases.csv rows.json summary.json shard.json"
echo "parallel_shards: $n shards through GNU parallel ($rows rows), merged = unsharded byte for byte: ${compared[*]}"
