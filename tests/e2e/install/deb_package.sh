#!/usr/bin/env bash
# `cpack -G DEB` makes a Debian package whose contents are the install
# layout under /usr; unpacked into a scratch root, its daemon runs an example.
source "$(dirname "$0")/../lib/common.sh"
command -v dpkg-deb >/dev/null || fail "dpkg-deb is missing"

# A copy of the build's CPack config so that concurrent tests share nothing.
( cd "$E2E_TMP" && cpack -G DEB --config "$BUILD_DIR/CPackConfig.cmake" -B "$E2E_TMP/pkg" >cpack.log 2>&1 ) ||
  fail "cpack failed: $(tail -5 "$E2E_TMP/cpack.log")"
deb=$(ls "$E2E_TMP"/pkg/indigologd_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "no .deb made: $(ls "$E2E_TMP/pkg")"

dpkg-deb -f "$deb" Package | grep -qx indigologd || fail "package name"
dpkg-deb -f "$deb" Depends | grep -q swi-prolog || fail "the package does not depend on SWI-Prolog"
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/indigologd ./usr/bin/indigolog-simulator ./usr/share/indigologd/prolog/indigologd.pl \
         ./usr/share/man/man1/indigologd.1 ./usr/lib/systemd/system/indigologd@.service \
         ./usr/share/indigologd/domains/wumpus/main.pl; do
  grep -q " $f\$" <<<"$contents" || fail "not in the package: $f"
done

root="$E2E_TMP/root"; dpkg -x "$deb" "$root"
cd "$E2E_TMP"
env -u INDIGOLOGD_HOME "$root/usr/bin/indigologd" "$root/usr/share/indigologd/domains/elevator/elevator.pl" \
  --trace t.jsonl --log-level debug 2>log.txt || fail "packaged daemon failed: $(tail -3 log.txt)"
grep -q "Prolog sources in $root/usr/share/indigologd/prolog" log.txt || fail "did not use the packaged Prolog"
grep -q '"status":"final"' t.jsonl || fail "no final end record"
pass "the .deb holds the install and its daemon runs"
