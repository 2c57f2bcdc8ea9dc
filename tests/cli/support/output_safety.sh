#!/bin/bash
# Output directories, figures and signals (issue 12, items 2, 3 and 9; docs/reliability.md
# section 12). One case per invocation:
#   output_safety.sh EXE FIXTURES WORK CASE
# Every case starts from an empty WORK. Fake gnuplots are put first on PATH: "ok" writes its
# png and svg outputs (the paths trackline passes with -e), "fail" exits 1, "hang" records its
# pid and sleeps. Long runs are backgrounded with job control on (set -m), so that SIGINT is
# not ignored by them as it is in a non-interactive shell's background jobs.
set -u
set -m
exe=$1 fixtures=$2 work=$3 case=$4
rm -rf "$work"
mkdir -p "$work/bin" || exit 1
cd "$work" || exit 1
fail() {
  echo "output_safety $case: $*"
  for f in stdout stderr bg.stderr; do [ -s "$f" ] && { echo "--- $f"; head -40 "$f"; }; done
  exit 1
}

# ---- fake gnuplots ------------------------------------------------------------------------
make_gnuplot() {  # make_gnuplot MODE DIR
  mkdir -p "$2"
  case $1 in
    ok) cat > "$2/gnuplot" <<'EOF'
#!/bin/sh
png=$(printf '%s' "$2" | sed -n "s/.*png = '\([^']*\)'.*/\1/p")
svg=$(printf '%s' "$2" | sed -n "s/.*svg = '\([^']*\)'.*/\1/p")
printf 'PNG' > "$png" && printf '<svg/>' > "$svg"
EOF
    ;;
    fail) printf '#!/bin/sh\necho "fake gnuplot: cannot render" >&2\nexit 1\n' > "$2/gnuplot" ;;
    hang) printf '#!/bin/sh\necho $$ >> "%s/gnuplot.pids"\nsleep 600\n' "$work" > "$2/gnuplot" ;;
  esac
  chmod +x "$2/gnuplot"
}
with_gnuplot() {  # with_gnuplot MODE CMD...: CMD with that fake gnuplot first on PATH
  local mode=$1
  shift
  make_gnuplot "$mode" "$work/gp-$mode"
  PATH="$work/gp-$mode:$PATH" "$@"
}

# Waits (up to 60 s) until a file matching the glob exists.
wait_for() {
  local i
  for i in $(seq 600); do
    compgen -G "$1" > /dev/null && return 0
    sleep 0.1
  done
  fail "nothing matched $1 after 60 s"
}
no_temporaries() {  # no_temporaries DIR
  local left
  left=$(find "$1" -name '.*.tmp.*')
  [ -z "$left" ] || fail "temporaries left behind: $left"
}
# Whether a live process of process group $1 is left. A zombie is dead: the killed shell's
# `sleep` is reparented to PID 1, which in a container may reap it only later.
group_alive() { ps -eo pgid=,stat= | awk -v g="$1" '$1 == g && $2 !~ /^Z/ { found = 1 } END { exit !found }'; }
# A copy of DIR's files, to compare with afterwards.
snapshot() { rm -rf "$2" && cp -a "$1" "$2"; }
same_as() {  # same_as DIR SNAPSHOT: the same files, byte for byte
  diff -r "$1" "$2" > diff.txt || fail "the previous outputs changed: $(cat diff.txt)"
}
check_manifest() {
  cmake -DDIR="$1" -P "$(dirname "$0")/check_manifest.cmake" > manifest.txt 2>&1 || fail "manifest: $(cat manifest.txt)"
}

short=$fixtures/short.yaml
# A run that takes minutes: 10^6 s at 0.01 s. Only backgrounded (`long_run DIR &`): the exec
# makes the background subshell trackline itself, so that $! is trackline's pid.
long_run() { exec "$exe" run "$short" --set simulation.duration=1000000 --no-figures --out "$1"; }

case $case in

# ---- item 2: one process per output directory ----------------------------------------------
lock)
  long_run out 2> bg.stderr &
  bg=$!
  wait_for 'out/.trajectory.csv.tmp.*'
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr
  code=$?
  kill -TERM $bg
  wait $bg
  [ $code -eq 75 ] || fail "second run into a busy directory: exit $code, expected 75"
  grep -qx "trackline: out is in use by another trackline (pid $bg); wait for it to finish or choose another --out" stderr ||
    fail "no 'in use by another trackline (pid $bg)' message"
  [ ! -e out/summary.json ] || fail "the refused run wrote summary.json"
  # Once the first has ended, the directory is free again.
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr || fail "run after the holder ended: exit $?"
  ;;

# A rerun that writes fewer files removes the files of the previous run, and only those.
stale)
  with_gnuplot ok "$exe" run "$short" --out out > stdout 2> stderr || fail "first run: exit $?"
  for f in route.png route.svg signals.png signals.svg; do [ -f out/$f ] || fail "first run wrote no $f"; done
  echo mine > out/notes.txt
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr || fail "--no-figures rerun: exit $?"
  for f in route.png route.svg signals.png signals.svg; do [ ! -e out/$f ] || fail "stale $f kept beside new data"; done
  [ "$(cat out/notes.txt)" = mine ] || fail "the user's own notes.txt was touched"
  check_manifest out
  "$exe" run "$short" --format mat --out out > stdout 2> stderr || fail "--format mat rerun: exit $?"
  for f in trajectory.csv route.gp signals.gp; do [ ! -e out/$f ] || fail "stale $f kept beside the MAT file"; done
  [ -f out/trajectory.mat ] || fail "no trajectory.mat"
  [ "$(cat out/notes.txt)" = mine ] || fail "the user's own notes.txt was touched"
  check_manifest out
  # A file the old manifest lists but that is no longer the one trackline wrote (its size
  # changed) is the user's: kept.
  "$exe" run "$short" --out out > stdout 2> stderr || fail "csv rerun: exit $?"
  echo "edited by hand" >> out/trajectory.csv
  "$exe" run "$short" --format mat --out out > stdout 2> stderr || fail "mat rerun: exit $?"
  grep -q "edited by hand" out/trajectory.csv || fail "an edited trajectory.csv was removed"
  ;;

# ---- issue 21 item 2: nothing removed that trackline did not write, or that changed since ----
stale_foreign)
  mkdir out
  echo "four years of work" > out/thesis.txt
  # Another tool's (or a hand-made) manifest, right size and all.
  printf '{"files": [{"path": "thesis.txt", "bytes": 19}, {"path": "/etc/hostname", "bytes": 1}]}\n' > out/manifest.json
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr || fail "run: exit $?"
  [ "$(cat out/thesis.txt)" = "four years of work" ] || fail "thesis.txt was removed"
  grep -q "^trackline: note: kept out/thesis.txt although out/manifest.json lists it: that manifest is not trackline's" \
    stderr || fail "no note naming thesis.txt"
  check_manifest out
  ;;

stale_changed)
  with_gnuplot ok "$exe" run "$short" --out out > stdout 2> stderr || fail "first run: exit $?"
  # The user replaced a figure by other content of the same size; the others are unchanged.
  [ "$(cat out/route.svg)" = "<svg/>" ] || fail "the fake gnuplot wrote no route.svg"
  printf 'MINE!!' > out/route.svg
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr || fail "rerun: exit $?"
  [ "$(cat out/route.svg)" = "MINE!!" ] || fail "the replaced route.svg was removed"
  grep -q "^trackline: note: kept out/route.svg although out/manifest.json lists it: its SHA-256 differs" stderr ||
    fail "no note naming route.svg"
  for f in route.png signals.png signals.svg; do [ ! -e out/$f ] || fail "unchanged stale $f kept"; done
  ;;

# ---- issue 21 item 2: no output written over the command's input (exit 64) --------------------
input_is_output)
  refused() {  # refused NAME FILE CMD...: CMD exits 64 naming FILE, which stays as it was
    local name=$1 file=$2
    shift 2
    cp "$file" before
    "$@" > stdout 2> stderr
    code=$?
    [ $code -eq 64 ] || fail "$name: exit $code, expected 64"
    grep -q "refusing to write .*: it is the command's input" stderr || fail "$name: no 'is the command's input' message"
    cmp -s before "$file" || fail "$name: its input $file was overwritten"
    no_temporaries .
  }
  cp "$short" model.yaml
  refused identify model.yaml "$exe" identify model.yaml --set disturbance.sine=[] --out .
  mkdir r && cp "$short" r/summary.json
  refused run r/summary.json "$exe" run r/summary.json --no-figures --out r
  mkdir c && cp "$short" c/results.json
  refused compare c/results.json "$exe" compare c/results.json --jobs 1 --no-figures --out c
  mkdir m && cp "$short" m/manoeuvre.json
  refused manoeuvre m/manoeuvre.json "$exe" manoeuvre turning-circle m/manoeuvre.json --out m
  # Through a symlink and a hard link to the input.
  mkdir l && ln -s ../model.yaml l/model.yaml
  refused identify-symlink model.yaml "$exe" identify model.yaml --set disturbance.sine=[] --out l
  mkdir h && ln model.yaml h/model.yaml
  refused identify-hardlink model.yaml "$exe" identify model.yaml --set disturbance.sine=[] --out h
  mkdir s && cp "$fixtures/sweep_base.yaml" s/ && cp "$fixtures/sweep_mc.yaml" s/summary.json
  refused sweep s/summary.json "$exe" sweep s/summary.json --jobs 1 --no-figures --out s
  # A replay into the directory of the manifest it replays would replace that manifest.
  "$exe" run "$short" --no-figures --out p > stdout 2> stderr || fail "run: exit $?"
  refused run--from p/manifest.json "$exe" run --from p/manifest.json --out p
  ln p/summary.json p/report.html
  refused report p/summary.json "$exe" report p
  for k in 0 1; do
    "$exe" sweep "$fixtures/sweep_grid.yaml" --shard $k/2 --no-figures --out g$k > stdout 2> stderr
    [ $? -le 1 ] || fail "sweep shard $k: exit $?"
  done
  mkdir mg && ln g0/rows.json mg/rows.json
  refused merge g0/rows.json "$exe" merge g0 g1 --no-figures --out mg
  ;;

# ---- issue 21 item 2: a link planted at a temporary's name is never followed ------------------
planted_temporary)
  make_gnuplot ok "$work/gp-ok"
  echo precious > victim
  mkdir out
  # The temporaries are .NAME.tmp.PID: sh plants the link with its own pid, then execs
  # trackline, which keeps it. trajectory.csv is streamed (open), summary.json written whole
  # (write), route.svg reserved for gnuplot (reserve).
  for name in trajectory.csv summary.json route.svg trajectory.mat; do
    format=csv
    [ $name = trajectory.mat ] && format=mat
    PATH="$work/gp-ok:$PATH" sh -c 'ln -s "$PWD/victim" "out/.$1.tmp.$$" && exec "$2" run "$3" --format "$4" --out out' \
      sh $name "$exe" "$short" $format > stdout 2> stderr
    code=$?
    [ "$(cat victim)" = precious ] || fail "$name: the victim behind the planted link was written"
    [ $code -eq 74 ] || fail "$name: exit $code, expected 74"
    grep -q "its temporary name .*$name.tmp.* is taken by a symbolic link" stderr || fail "$name: no message"
    rm -f out/.$name.tmp.*
    [ -z "$(ls -A out)" ] || fail "$name: files were written: $(ls -A out)"
  done
  ;;

merge_out_is_input)
  spec=$fixtures/sweep_grid.yaml
  for k in 0 1; do
    "$exe" sweep "$spec" --shard $k/2 --no-figures --out s$k > stdout 2> stderr
    [ $? -le 1 ] || fail "sweep shard $k: exit $?"
  done
  snapshot s0 s0.before
  for out in s0 ./s0/ s0/sub .; do
    "$exe" merge s0 s1 --no-figures --out $out > stdout 2> stderr
    code=$?
    [ $code -eq 64 ] || fail "merge --out $out: exit $code, expected 64"
    grep -q "the merge input s0" stderr || fail "merge --out $out: the message does not name the input"
    [ ! -s stdout ] || fail "merge --out $out printed: $(cat stdout)"
  done
  same_as s0 s0.before
  [ ! -e s0/sub ] || fail "s0/sub was created"
  ;;

# merge says "merged" only once its files are committed: here the commit fails (cases.csv is
# a directory), so stdout stays empty.
merge_prints_after_commit)
  spec=$fixtures/sweep_grid.yaml
  for k in 0 1; do "$exe" sweep "$spec" --shard $k/2 --no-figures --out s$k > /dev/null 2>&1; done
  mkdir -p out/cases.csv
  "$exe" merge s0 s1 --no-figures --out out > stdout 2> stderr
  code=$?
  [ $code -eq 74 ] || fail "exit $code, expected 74"
  [ ! -s stdout ] || fail "stdout before a failed commit: $(cat stdout)"
  ;;

# ---- item 3: figures never cost data ---------------------------------------------------------
# gnuplot fails: every command that renders writes its data, scripts and a true manifest and
# exits 69 naming the figure and the reason.
gnuplot_fails)
  spec=$fixtures/sweep_grid.yaml
  check_69() {  # check_69 DIR DATA... (after a command run into DIR)
    local dir=$1
    shift
    [ $code -eq 69 ] || fail "$dir: exit $code, expected 69"
    grep -q "^trackline: figure not rendered: gnuplot failed on .* (exit status 1)\$" stderr ||
      fail "$dir: no 'figure not rendered: ... (exit status 1)' line"
    for f in "$@" manifest.json; do [ -f "$dir/$f" ] || fail "$dir: $f was not written"; done
    [ -z "$(find "$dir" -name '*.png' -o -name '*.svg')" ] || fail "$dir: a rendering of a failed figure exists"
    no_temporaries "$dir"
    check_manifest "$dir"
  }
  with_gnuplot fail "$exe" run "$short" --out run > stdout 2> stderr; code=$?
  check_69 run trajectory.csv summary.json route.gp signals.gp
  with_gnuplot fail "$exe" compare "$short" --out compare > stdout 2> stderr; code=$?
  check_69 compare results.json comparison.md route.gp
  for k in 0 1; do "$exe" sweep "$spec" --shard $k/2 --no-figures --out s$k > /dev/null 2>&1; done
  # sweep_grid has failing cases (exit 1): a sweep without them.
  with_gnuplot fail "$exe" sweep "$spec" --out sweep > stdout 2> stderr; code=$?
  [ $code -eq 1 ] || fail "sweep with failed cases and a failed figure: exit $code, expected 1"
  grep -q "figure not rendered: gnuplot failed on .*itae.gp" stderr || fail "sweep: the failed figure is not reported"
  for f in cases.csv rows.json summary.json shard.json itae.gp manifest.json; do [ -f sweep/$f ] || fail "sweep: no $f"; done
  check_manifest sweep
  with_gnuplot fail "$exe" sweep "$fixtures/sweep_mc.yaml" --out mc > stdout 2> stderr; code=$?
  check_69 mc cases.csv rows.json summary.json itae.gp
  with_gnuplot fail "$exe" merge s0 s1 --out merged > stdout 2> stderr; code=$?
  [ $code -eq 1 ] || fail "merge with failed cases and a failed figure: exit $code, expected 1"
  for f in cases.csv rows.json summary.json itae.gp manifest.json; do [ -f merged/$f ] || fail "merge: no $f"; done
  grep -q "^merged 2 directories" stdout || fail "merge: no 'merged' line"
  check_manifest merged
  with_gnuplot fail "$exe" manoeuvre turning-circle "$short" --out manoeuvre > stdout 2> stderr; code=$?
  check_69 manoeuvre manoeuvre.json
  ;;

reproduce_gnuplot_fails)
  with_gnuplot fail "$exe" reproduce --step 0.05 --out paper > stdout 2> stderr; code=$?
  [ $code -eq 69 ] || fail "reproduce: exit $code, expected 69"
  for f in table2.md results.json figure4.gp manifest.json; do [ -f paper/$f ] || fail "reproduce: no $f"; done
  [ -z "$(find paper -name '*.png')" ] || fail "reproduce: a rendering of a failed figure exists"
  check_manifest paper
  ;;

# gnuplot hangs: killed (with its process group) after --figure-timeout, data kept, exit 69.
gnuplot_hangs)
  with_gnuplot hang "$exe" run "$short" --figure-timeout 0.5 --out run > stdout 2> stderr
  code=$?
  [ $code -eq 69 ] || fail "exit $code, expected 69"
  grep -q "^trackline: figure not rendered: gnuplot did not finish .*route.gp within 0.5 s (--figure-timeout); killed\$" stderr ||
    fail "no timeout message"
  for f in trajectory.csv summary.json route.gp signals.gp manifest.json; do [ -f run/$f ] || fail "no $f"; done
  check_manifest run
  no_temporaries run
  sleep 0.2
  for pid in $(cat gnuplot.pids); do
    # The fake's `sleep 600` is in its process group: killed too, so no process of it is left.
    ! group_alive "$pid" || fail "gnuplot's process group $pid is still running"
  done
  ;;

# SIGTERM / SIGINT: the command dies by the signal (143 / 130) after removing its temporaries;
# the previous complete outputs stay byte for byte.
signal_run_TERM | signal_run_INT)
  sig=${case#signal_run_}
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr || fail "first run: exit $?"
  snapshot out out.before
  long_run out 2> bg.stderr > /dev/null &
  bg=$!
  wait_for 'out/.trajectory.csv.tmp.*'
  kill -$sig $bg
  wait $bg
  code=$?
  expected=$((128 + $(kill -l $sig)))
  [ $code -eq $expected ] || fail "exit $code after SIG$sig, expected $expected"
  no_temporaries out
  same_as out out.before
  ;;

# ... also while gnuplot runs: gnuplot is killed with trackline.
signal_gnuplot)
  "$exe" run "$short" --no-figures --out out > stdout 2> stderr || fail "first run: exit $?"
  snapshot out out.before
  # A simple command, not the function with_gnuplot, so that $! is trackline's pid.
  make_gnuplot hang "$work/gp-hang"
  PATH="$work/gp-hang:$PATH" "$exe" run "$short" --out out > /dev/null 2> bg.stderr &
  bg=$!
  wait_for gnuplot.pids
  kill -TERM $bg
  wait $bg
  code=$?
  [ $code -eq 143 ] || fail "exit $code after SIGTERM, expected 143"
  sleep 0.2
  for pid in $(cat gnuplot.pids); do ! group_alive "$pid" || fail "gnuplot ($pid) outlived trackline"; done
  no_temporaries out
  same_as out out.before
  ;;

# A sweep into an existing directory it cannot write fails (73) before computing anything. Run
# as the unprivileged user nobody (root writes anywhere).
sweep_unwritable)
  # The unprivileged user can reach nothing of the checkout or the build (a clone inside a
  # 0700 directory or a home directory): what it runs and reads is copied into a directory of
  # its own under /tmp (world-searchable by definition; $TMPDIR may be private), docs/
  # reliability.md section 21.
  open=$(mktemp -d /tmp/trackline-unwritable.XXXXXX) || fail "mktemp"
  trap 'rm -rf "$open"' EXIT
  cp "$exe" "$open/trackline" && cp "$fixtures/sweep_mc.yaml" "$fixtures/sweep_base.yaml" "$open/" || fail "copy"
  mkdir "$open/ro" && chmod 555 "$open/ro" && chmod 755 "$open" "$open/trackline" && chmod 644 "$open"/*.yaml
  (cd "$open" && setpriv --reuid=65534 --regid=65534 --clear-groups ./trackline sweep sweep_mc.yaml --no-figures \
    --out ro) > stdout 2> stderr
  code=$?
  [ $code -eq 73 ] || fail "exit $code, expected 73"
  grep -qx "trackline: cannot write into output directory ro: Permission denied" stderr || fail "no 'cannot write into' message"
  [ ! -s stdout ] || fail "it started computing: $(cat stdout)"
  ;;

# ---- item 9: stdout that cannot be written is exit 74 ----------------------------------------
full_device)
  for args in "--help" "--version" "run --help" "sweep --help"; do
    # shellcheck disable=SC2086
    "$exe" $args > /dev/full 2> stderr
    code=$?
    [ $code -eq 74 ] || fail "trackline $args > /dev/full: exit $code, expected 74"
    grep -qx "trackline: cannot write standard output" stderr || fail "trackline $args > /dev/full: no message"
  done
  ;;

closed_pipe)
  # A pipe whose reader has gone: every write fails with EPIPE (deterministic, unlike `| head`,
  # whose reader may still be there for a short output). Python restores SIGPIPE's default in
  # the child, as a shell does.
  closed() {
    /usr/bin/python3 -c '
import os, subprocess, sys
r, w = os.pipe()
os.close(r)
p = subprocess.run(sys.argv[1:], stdout=w, stderr=subprocess.PIPE)
sys.stderr.buffer.write(p.stderr)
sys.exit(p.returncode if p.returncode >= 0 else 128 - p.returncode)' "$@"
  }
  for args in "defaults" "check $short" "run $short --no-figures --out run"; do
    # shellcheck disable=SC2086
    closed "$exe" $args 2> stderr
    code=$?
    [ $code -eq 74 ] || fail "trackline $args into a closed pipe: exit $code, expected 74"
    grep -qx "trackline: cannot write standard output" stderr || fail "trackline $args: no message"
  done
  ;;

*) fail "unknown case" ;;
esac
echo "output_safety $case: ok"
