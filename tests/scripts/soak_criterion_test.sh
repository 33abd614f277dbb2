#!/usr/bin/env bash
# scripts/soak-studio --analyse on synthetic one-hour CSVs with known answers: a flat RSS that
# swings in a 60 MB band from lap to lap passes; the same band on top of a 30 MB/hour leak
# fails; growth during the warm-up only passes; a corrupt line is named with file and line.
set -uo pipefail
soak=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
# make_csv FILE LEAK_MB_PER_HOUR: samples every 10 s for an hour; RSS climbs from 30 to 400 MB in
# the first 120 s, then swings +-30 MB with a 44 s lap (the demo's), plus the leak.
make_csv() {
  awk -v leak="$2" 'BEGIN {
    print "elapsed_s,rss_kb,cpu_s"
    for (t = 0; t <= 3600; t += 10) {
      base = t < 120 ? 30 + 370 * t / 120 : 400
      swing = (int(t / 44) % 2 ? 30 : -30) * (t < 120 ? 0 : 1)
      printf "%d,%d,%.1f\n", t, (base + swing + leak * t / 3600) * 1024, t * 0.45
    }
  }' >"$1"
}
expect() {  # WANT_RC DESCRIPTION ARGS...
  local want=$1 what=$2
  shift 2
  out=$("$soak" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL: $what: exit $rc, expected $want"
    echo "$out"
    fail=1
  else
    echo "ok: $what (exit $rc)"
  fi
}
make_csv "$dir/flat.csv" 0
make_csv "$dir/leak.csv" 30
make_csv "$dir/small.csv" 10
expect 0 "flat RSS in a 60 MB band" --analyse "$dir/flat.csv"
expect 2 "a 30 MB/hour leak under the band" --analyse "$dir/leak.csv"
expect 0 "a 10 MB/hour growth is within the 20 MB bound" --analyse "$dir/small.csv"
expect 2 "the same 10 MB/hour growth with a 5 MB bound" --analyse "$dir/small.csv" --bound-mb 5
# The band alone would fail a peak-minus-baseline rule: check that the figures say so.
out=$("$soak" --analyse "$dir/flat.csv")
echo "$out" | grep -q "band 60.0 MB" || { echo "FAIL: band not reported: $out"; fail=1; }
sed '20s/.*/12x,garbage/' "$dir/flat.csv" >"$dir/bad.csv"
out=$("$soak" --analyse "$dir/bad.csv" 2>&1)
[ $? -eq 2 ] && echo "$out" | grep -q "bad.csv:20: expected elapsed_s,rss_kb,cpu_s" \
  || { echo "FAIL: corrupt line not named: $out"; fail=1; }
exit $fail
