#!/usr/bin/env bash
# A command writes all its outputs or none, never leaves a temporary file, and never lets one
# output replace another. Each case runs in a scratch folder.
# usage: outputs.sh CASE BCCSPLINE
#   render_failed_output  render with one image that cannot be written (a folder that is missing
#                         or cannot hold files) writes none: no new -o image, an old one unchanged
#   render_same_output    -o and --error-image / --depth-image naming one file (another spelling,
#                         a link to its folder, a hard link) are refused before any work
#   long_name             a 250-byte output name (legal) is written: the temporary name fits
#   figures_write_failure figures that fails mid-run leaves nothing: no panels, no folders of its
#                         own, an old sheet unchanged
#   figures_rename_failure figures whose last rename fails (a folder in the way) puts back what
#                         it had already replaced and removes what it had added
#   interrupted           SIGINT and SIGTERM during a large convert's write: the temporary file
#                         is removed and the exit status is the signal's
#   figures_interrupted   SIGINT during figures (after its three sheets, during the error table),
#                         once and twice in a row, into a new folder and into an old one: no
#                         temporary file and no folder of its own is left, the old files unchanged
#   killed                a convert killed by SIGKILL leaves its temporary file; the next write of
#                         the same target removes it, but not the temporary file of a live run
#   file_size_limit       render and convert under a file-size limit (ulimit -f, whose SIGXFSZ
#                         would kill them mid-write) fail with a message and leave nothing
set -u
case_name=$1
cli=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; ls -laR "$dir" | head -n 60; exit 1; }
# Every entry below the folder, hidden ones included, with the checksum of each file.
snapshot() { (cd "$dir" && find . -path ./err -prune -o -print | sort | while read -r f; do
  if [ -f "$f" ]; then echo "$f $(cksum <"$f")"; else echo "$f"; fi; done); }
render=(render --signal ml --resolution 8 --filter bcc1 --size 16 --quiet)

case $case_name in
  render_failed_output)
    cd "$dir" || exit 1
    echo "old image" >old.png
    before=$(snapshot)
    for bad in "--error-image /proc/e.png" "--error-image nodir/e.png" "--depth-image /proc/d.exr"; do
      for out in new.png old.png; do
        # shellcheck disable=SC2086
        if "$cli" "${render[@]}" -o "$out" $bad 2>err; then fail "render -o $out $bad succeeded"; fi
        grep -q "cannot create a temporary file in" err || fail "stderr: $(cat err)"
        [ "$(snapshot)" = "$before" ] || fail "render -o $out $bad left or changed files"
      done
    done
    ;;
  render_same_output)
    cd "$dir" || exit 1
    mkdir sub
    ln -s sub link
    echo "old image" >sub/x.exr
    ln sub/x.exr hard.exr
    before=$(snapshot)
    for pair in "-o x.png --error-image ./x.png" "-o sub/y.png --error-image link/y.png" \
                "-o sub/../z.png --error-image z.png" "-o sub/x.exr --depth-image link/x.exr" \
                "-o hard.exr --depth-image sub/x.exr" "-o a.png --error-image e.exr --depth-image ./e.exr"; do
      # shellcheck disable=SC2086
      if "$cli" "${render[@]}" $pair 2>err; then fail "render $pair succeeded"; fi
      grep -q "name the same file" err || fail "render $pair: stderr: $(cat err)"
      [ "$(snapshot)" = "$before" ] || fail "render $pair left or changed files"
    done
    ;;
  long_name)
    cd "$dir" || exit 1
    png=$(printf 'n%.0s' $(seq 246)).png  # 250 bytes
    nrrd=$(printf 'n%.0s' $(seq 245)).nrrd
    "$cli" "${render[@]}" -o "$png" >/dev/null 2>err || fail "render to a 250-byte name: $(cat err)"
    head -c 64 /dev/zero >v.raw
    "$cli" convert v.raw --dims 4,4,4 --type uint8 -o "$nrrd" 2>err || fail "convert to a 250-byte name: $(cat err)"
    rm err
    [ "$(ls -A | sort)" = "$(printf '%s\n' "$nrrd" "$png" v.raw | sort)" ] || fail "files: $(ls -A)"
    ;;
  figures_write_failure)
    # A file where figures needs its folder figure5 makes it fail mid-run, after figure4's 18
    # panels and its sheet were written, as a full disk would (which cannot be had on demand).
    cd "$dir" || exit 1
    mkdir fig
    echo "old sheet" >fig/figure4.png
    echo "not a folder" >fig/figure5
    before=$(snapshot)
    if "$cli" figures -o fig --size 24 --table-size 64 --points 1000 --no-brain --quiet 2>err; then
      fail "figures succeeded with a file at figure5"
    fi
    grep -q "cannot create the output folder 'fig/figure5'" err || fail "stderr: $(cat err)"
    [ "$(snapshot)" = "$before" ] || fail "figures left or changed files"
    ;;
  figures_rename_failure)
    cd "$dir" || exit 1
    mkdir -p fig/figure4 fig/table.json
    echo "old sheet" >fig/figure4.png
    echo "old panel" >fig/figure4/bcc1_32_iso.png
    before=$(snapshot)
    if "$cli" figures -o fig --size 24 --table-size 64 --points 1000 --no-brain --quiet 2>err; then
      fail "figures succeeded with a folder at table.json"
    fi
    grep -q "table.json.*renaming the temporary file onto it" err || fail "stderr: $(cat err)"
    [ "$(snapshot)" = "$before" ] || fail "figures left or changed files"
    ;;
  interrupted)
    cd "$dir" || exit 1
    # 400³ uint8 (a sparse file) becomes 256 MB of float NRRD: the write takes a while.
    truncate -s 64000000 big.raw
    set -m  # background jobs of a script ignore SIGINT otherwise
    for sig in INT TERM; do
      caught=0
      for attempt in 1 2 3; do
        "$cli" convert big.raw --dims 400,400,400 --type uint8 -o big.nrrd 2>err &
        pid=$!
        seen=0
        for _ in $(seq 2000); do
          if ls -A | grep -q '^\.big\.nrrd\.tmp-'; then seen=1; break; fi
          kill -0 "$pid" 2>/dev/null || break
          sleep 0.005
        done
        [ "$seen" = 1 ] && kill -s "$sig" "$pid"
        wait "$pid"
        status=$?
        rm -f big.nrrd
        if [ "$seen" = 1 ] && [ "$status" -ne 0 ]; then caught=1; break; fi
        # The write finished before the signal: try again.
      done
      [ "$caught" = 1 ] || fail "SIG$sig never arrived during the write"
      expected=$((128 + $(kill -l "$sig")))
      [ "$status" -eq "$expected" ] || fail "SIG$sig: exit status $status, expected $expected ($(cat err))"
      rm err
      [ "$(ls -A)" = "big.raw" ] || fail "SIG$sig left: $(ls -A)"
    done
    ;;
  interrupt_ignored)
    cd "$dir" || exit 1
    # A caller that ignores SIGINT (nohup, a background job) keeps the program running through
    # it: the write completes, whatever handlers the libraries loaded later install.
    truncate -s 64000000 big.raw
    (trap '' INT; exec "$cli" convert big.raw --dims 400,400,400 --type uint8 -o big.nrrd 2>err) &
    pid=$!
    seen=0
    for _ in $(seq 2000); do
      if ls -A | grep -q '^\.big\.nrrd\.tmp-'; then seen=1; break; fi
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.005
    done
    [ "$seen" = 1 ] || fail "the write was never seen under way"
    kill -s INT "$pid"
    wait "$pid"
    status=$?
    [ "$status" -eq 0 ] || fail "an ignored SIGINT ended the program: exit status $status ($(cat err))"
    [ "$(stat -c %s big.nrrd)" -gt 256000000 ] || fail "big.nrrd is not complete"
    ;;
  figures_interrupted)
    cd "$dir" || exit 1
    mkdir old
    echo "old sheet" >old/figure4.png
    mkdir old/figure5
    echo "old panel" >old/figure5/bcc3_32_iso.png
    set -m  # background jobs of a script ignore SIGINT otherwise
    # Each run: the output folder, how many SIGINTs in a row.
    for run in "new/fig 1" "new/fig 2" "old 1" "old 2"; do
      set -- $run
      out=$1 count=$2
      before=$(snapshot)
      "$cli" figures -o "$out" --size 24 --table-size 64 --points 1000 --no-brain --quiet 2>err &
      pid=$!
      seen=0
      # The three sheets are written (as temporary files), then the error table is measured.
      for _ in $(seq 3000); do
        if [ -n "$(find . -name '.figure_cc.png.tmp-*' 2>/dev/null)" ]; then seen=1; break; fi
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.01
      done
      [ "$seen" = 1 ] || fail "figures -o $out: no sheet was written ($(cat err))"
      for _ in $(seq "$count"); do kill -s INT "$pid"; done
      wait "$pid"
      status=$?
      [ "$status" -eq 130 ] || fail "figures -o $out, $count SIGINT: exit status $status ($(cat err))"
      rm err
      [ "$(snapshot)" = "$before" ] || fail "figures -o $out, $count SIGINT left or changed files"
    done
    ;;
  killed)
    cd "$dir" || exit 1
    truncate -s 134217728 big.raw  # sparse; written as 512 MiB of floats, a wide window to catch
    head -c 64 /dev/zero >small.raw
    temporaries() { ls -A | grep '^\.big\.nrrd\.tmp-'; }
    # Starts a large convert and waits until its temporary file exists; sets pid and live (the
    # file). Fails (1) when the convert finished before its file was seen: the caller tries again.
    start_convert() {
      "$cli" convert big.raw --dims 512,512,512 --type uint8 -o big.nrrd 2>/dev/null &
      pid=$!
      for _ in $(seq 6000); do
        live=$(temporaries)
        [ -n "$live" ] && return 0
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.005
      done
      wait "$pid" 2>/dev/null
      rm -f big.nrrd
      return 1
    }
    stale=
    for attempt in 1 2 3 4 5; do
      start_convert || continue
      kill -s KILL "$pid"
      wait "$pid" 2>/dev/null
      stale=$(temporaries)
      [ -n "$stale" ] && break
      rm -f big.nrrd  # the write finished before the signal: try again
    done
    [ -n "$stale" ] || fail "SIGKILL left no temporary file (nothing to test)"
    # Another run writing the same target: the dead run's file goes, and the target is written.
    "$cli" convert small.raw --dims 4,4,4 --type uint8 -o big.nrrd 2>err || fail "convert: $(cat err)"
    [ -z "$(temporaries)" ] || fail "the stale temporary file was kept: $(temporaries)"
    [ -s big.nrrd ] || fail "no big.nrrd"
    # A run that is alive keeps its temporary file while another writes the same target. It is
    # stopped (SIGSTOP) while the other runs, so that it cannot finish and rename its file first.
    stopped=
    for attempt in 1 2 3 4 5; do
      start_convert || continue
      kill -s STOP "$pid"
      if [ -e "$live" ]; then stopped=1; break; fi
      kill -s CONT "$pid"  # it finished between the look and the stop: try again
      wait "$pid" 2>/dev/null
    done
    [ -n "$stopped" ] || fail "no convert could be stopped while writing (nothing to test)"
    "$cli" convert small.raw --dims 4,4,4 --type uint8 -o big.nrrd 2>err || fail "convert: $(cat err)"
    [ -e "$live" ] || fail "the temporary file of a live run was removed"
    kill -s TERM "$pid" 2>/dev/null
    kill -s CONT "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    rm -f err
    [ "$(ls -A | sort)" = "$(printf 'big.nrrd\nbig.raw\nsmall.raw')" ] || fail "files: $(ls -A)"
    ;;
  file_size_limit)
    cd "$dir" || exit 1
    echo "old image" >old.exr
    head -c 8192 /dev/zero >v.raw
    before=$(snapshot)
    # A 1300 KiB limit: OpenCL's compiler writes smaller files of its own each run (PoCL's
    # preprocessed source, over 1000 KiB for the exact method's ray caster); the 800² float
    # image (about 1.8 MB) and the 32 KiB volume (with a 4 KiB limit) are larger. No trap here:
    # the program itself must not die of SIGXFSZ.
    for out in new.exr old.exr; do
      (ulimit -f 1300; exec "$cli" render --signal ml --resolution 8 --filter bcc1 --size 800 --quiet -o "$out") 2>err
      status=$?
      [ "$status" -eq 1 ] || fail "render -o $out: exit status $status, expected 1 ($(cat err))"
      grep -q "cannot write image '$out'.*[Ff]ile too large" err || fail "render stderr: $(cat err)"
      rm err
      [ "$(snapshot)" = "$before" ] || fail "render -o $out left or changed files"
    done
    (ulimit -f 4; exec "$cli" convert v.raw --dims 64,64,2 --type uint8 -o v.nrrd) 2>err
    status=$?
    [ "$status" -eq 1 ] || fail "convert: exit status $status, expected 1 ($(cat err))"
    grep -q "v.nrrd.*[Ff]ile too large" err || fail "convert stderr: $(cat err)"
    rm err
    [ "$(snapshot)" = "$before" ] || fail "convert left or changed files"
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "ok: $case_name"
