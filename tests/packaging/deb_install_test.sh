#!/usr/bin/env bash
# Builds the Debian package with cpack, checks its control fields, contents and dependencies,
# unpacks it into a scratch root and runs the installed programs there.
# Usage: deb_install_test.sh BUILD_DIR VERSION WITH_STUDIO(0|1)
set -euo pipefail
build=$1
version=$2
studio=$3
app_id=io.github.parkmap.studio

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
step() { echo "--- $*"; }

for tool in cpack dpkg-deb dpkg-shlibdeps dpkg-query readelf groff lexgrog desktop-file-validate \
  appstreamcli; do
  command -v "$tool" >/dev/null || fail "$tool is missing (packaging/debian-packages.txt lists its package)"
done

tmp=$(mktemp -d /tmp/parkmap-deb-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

step "cpack"
(cd "$build" && cpack -G DEB -B "$tmp/pkg") >"$tmp/cpack.log" 2>&1 || {
  cat "$tmp/cpack.log" >&2
  fail "cpack failed"
}
deb="$tmp/pkg/parkmap_${version}_amd64.deb"
[ -f "$deb" ] || fail "expected $deb; cpack made: $(ls "$tmp/pkg")"

step "control fields"
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = parkmap ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version)"
[ "$(field Architecture)" = amd64 ] || fail "Architecture: $(field Architecture)"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
depends=$(field Depends)
echo "Depends: $depends"
# Names of the packages in Depends, one per line (versions and alternatives stripped).
dep_names=$(echo "$depends" | tr ',|' '\n\n' | sed -E 's/\(.*\)//; s/^ +//; s/ +$//' | sort -u)

step "contents"
dpkg-deb -c "$deb" | awk '{print $NF}' | sed 's|^\./|/|' >"$tmp/files"
expect_file() { grep -qx "$1" "$tmp/files" || fail "the package lacks $1"; }
expect_file /usr/bin/parkmap
expect_file /usr/share/parkmap/demo.log.gz
expect_file /usr/share/man/man1/parkmap.1.gz
expect_file /usr/bin/parkmap-lms-sim
expect_file /usr/share/man/man1/parkmap-lms-sim.1.gz
if [ "$studio" = 1 ]; then
  expect_file /usr/bin/parkmap-studio
  expect_file /usr/share/man/man1/parkmap-studio.1.gz
  expect_file "/usr/share/applications/$app_id.desktop"
  expect_file "/usr/share/metainfo/$app_id.metainfo.xml"
  expect_file "/usr/share/icons/hicolor/scalable/apps/$app_id.svg"
fi
if grep -q "^/usr/share/applications/" "$tmp/files" && [ "$studio" != 1 ]; then
  fail "a .desktop file without the studio"
fi

step "unpack into a scratch root"
root="$tmp/root"
dpkg-deb -x "$deb" "$root"

step "dependencies: every shared library the programs need comes from a package in Depends"
# The package owning a file; with merged /usr the dynamic loader and dpkg may name the same
# file /lib/... or /usr/lib/....
owner_of() {
  local p=$1 alt
  case "$p" in
    /usr/*) alt=${p#/usr} ;;
    *) alt=/usr$p ;;
  esac
  for q in "$p" "$alt" "$(readlink -f "$p")"; do
    dpkg-query -S "$q" 2>/dev/null | head -n1 | cut -d: -f1 && return 0
  done
  return 0
}
for exe in "$root"/usr/bin/*; do
  if readelf -d "$exe" | grep -Eq 'R(UN)?PATH'; then
    fail "$(basename "$exe") carries an RPATH/RUNPATH: $(readelf -d "$exe" | grep -E 'R(UN)?PATH')"
  fi
  ldd "$exe" >"$tmp/ldd"
  ! grep -q "not found" "$tmp/ldd" || fail "$(basename "$exe"): $(grep "not found" "$tmp/ldd")"
  # The program interpreter (the dynamic loader) is named NEEDED too when the code calls into
  # it (__tls_get_addr, for thread_local in position-independent code); ldd lists it by path.
  interp=$(readelf -l "$exe" | sed -n 's/.*Requesting program interpreter: \(.*\)\]/\1/p')
  for lib in $(readelf -d "$exe" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p'); do
    path=$(awk -v l="$lib" '$1 == l && $2 == "=>" {print $3}' "$tmp/ldd")
    if [ -z "$path" ] && [ -n "$interp" ] && [ "$lib" = "$(basename "$interp")" ]; then
      path=$interp
    fi
    [ -n "$path" ] || fail "$(basename "$exe") needs $lib, which the loader does not resolve"
    owner=$(owner_of "$path")
    [ -n "$owner" ] || fail "$(basename "$exe") needs $path, which no installed package provides"
    echo "$dep_names" | grep -qx "$owner" ||
      fail "$(basename "$exe") needs $path from $owner, which is not in Depends: $depends"
  done
done

step "installed parkmap runs"
pm="$root/usr/bin/parkmap"
out=$("$pm" --version)
[ "$out" = "parkmap $version" ] || fail "parkmap --version printed '$out'"
"$pm" --help | grep -q "export MAP.json" || fail "parkmap --help does not list export"
"$pm" params --defaults >"$tmp/params.json" || fail "parkmap params --defaults failed"
"$root/usr/bin/parkmap-lms-sim" --help | grep -q "SICK LMS" || fail "parkmap-lms-sim --help failed"
info=$("$pm" info "$root/usr/share/parkmap/demo.log.gz") || fail "parkmap info on the demo log failed"
echo "$info"
echo "$info" | grep -Eiq 'scans[^0-9]*[1-9]' || fail "parkmap info did not report any scans"
if [ "$studio" = 1 ]; then
  out=$(QT_QPA_PLATFORM=offscreen "$root/usr/bin/parkmap-studio" --version 2>&1) ||
    fail "parkmap-studio --version failed: $out"
  echo "$out" | grep -q "$version" || fail "parkmap-studio --version printed '$out'"
fi

step "man pages"
pages=(parkmap parkmap-lms-sim)
[ "$studio" = 1 ] && pages+=(parkmap-studio)
for page in "${pages[@]}"; do
  gz="$root/usr/share/man/man1/$page.1.gz"
  warnings=$(zcat "$gz" | groff -man -Tutf8 -ww -z 2>&1)
  [ -z "$warnings" ] || fail "$page.1: groff warnings: $warnings"
  lexgrog "$gz" | grep -q "$page" || fail "$page.1: mandb cannot read its NAME section"
done

if [ "$studio" = 1 ]; then
  step "desktop entry and AppStream metainfo"
  desktop="$root/usr/share/applications/$app_id.desktop"
  desktop-file-validate "$desktop" || fail "desktop-file-validate $app_id.desktop"
  appstreamcli validate --no-net --pedantic "$root/usr/share/metainfo/$app_id.metainfo.xml" ||
    fail "appstreamcli validate $app_id.metainfo.xml"
  grep -qx "Icon=$app_id" "$desktop" || fail "the desktop entry's Icon is not $app_id"
  exec_name=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")
  [ -x "$root/usr/bin/$exec_name" ] || fail "the desktop entry runs $exec_name, not installed"
fi

echo "PASS: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) installs and runs"
