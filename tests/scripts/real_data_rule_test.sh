#!/usr/bin/env bash
# The real-data rule (README "Real data"): with PARKMAP_DATA pointing at an empty folder the
# real-log tests are skipped, each with a line naming the missing file and PARKMAP_DATA, and
# the binary exits 0; with PARKMAP_REQUIRE_DATA=1 they fail.
#   real_data_rule_test.sh CORE_TEST_BINARY
set -uo pipefail
bin=$1
empty=$(mktemp -d)
trap 'rm -rf "$empty"' EXIT
filter='RealLogs.*:Data/RealCarmenLog.*:Data/RealLog.*'
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$(env -u PARKMAP_REQUIRE_DATA PARKMAP_DATA="$empty" "$bin" --gtest_filter="$filter" 2>&1)
rc=$?
[ $rc -eq 0 ] || fail "without data the real-log tests must skip (exit 0), got exit $rc: $out"
# Per-test result lines end with the test's time ("(0 ms)"); gtest's summary repeats the names.
ran=$(grep -cE '^\[       OK \] .* \([0-9]+ ms\)$' <<<"$out" || true)
[ "$ran" -eq 0 ] || fail "$ran real-log test(s) passed without their data: $out"
skipped=$(grep -cE '^\[  SKIPPED \] .* \([0-9]+ ms\)$' <<<"$out" || true)
[ "$skipped" -ge 10 ] || fail "expected >= 10 skipped real-log tests, got $skipped: $out"
named=$(grep -c "real data missing: $empty/.* (set PARKMAP_DATA" <<<"$out" || true)
[ "$named" -ge "$skipped" ] || fail "each skip names the file and PARKMAP_DATA ($named of $skipped): $out"

out=$(PARKMAP_REQUIRE_DATA=1 PARKMAP_DATA="$empty" "$bin" --gtest_filter="$filter" 2>&1)
rc=$?
[ $rc -ne 0 ] || fail "with PARKMAP_REQUIRE_DATA=1 a missing log must fail the run: $out"
failed=$(grep -cE '^\[  FAILED  \] .* \([0-9]+ ms\)$' <<<"$out" || true)
[ "$failed" -ge 10 ] || fail "expected the real-log tests to fail under PARKMAP_REQUIRE_DATA=1: $out"
grep -q 'PARKMAP_REQUIRE_DATA=1' <<<"$out" || fail "the failure says why: $out"
echo "ok: $skipped skipped without data, failed under PARKMAP_REQUIRE_DATA=1"
