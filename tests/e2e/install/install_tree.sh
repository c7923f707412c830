#!/usr/bin/env bash
# `cmake --install` into a prefix, then the prefix moved elsewhere: the
# installed daemon runs an example from another folder with the Prolog it
# installed (not the source tree's), finds its device programs beside it,
# and the man page and the systemd unit are in place.
source "$(dirname "$0")/../lib/common.sh"

cmake --install "$BUILD_DIR" --prefix "$E2E_TMP/first" >/dev/null || fail "cmake --install failed"
mv "$E2E_TMP/first" "$E2E_TMP/moved"           # relocatable: no path of the first prefix is kept
prefix="$E2E_TMP/moved"

for f in bin/indigologd bin/indigolog-simulator bin/indigolog-elevator bin/indigolog-wumpus \
         share/indigologd/prolog/indigologd.pl share/indigologd/domains/elevator/elevator.pl \
         share/man/man1/indigologd.1 lib/systemd/system/indigologd@.service \
         share/doc/indigologd/README.md share/doc/indigologd/LICENSE; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
grep -q "ExecStart=.*/bin/indigologd" "$prefix/lib/systemd/system/indigologd@.service" ||
  fail "the unit does not start the daemon"

app="$E2E_TMP/app"; mkdir -p "$app"
cp "$prefix/share/indigologd/domains/elevator/elevator.pl" "$app/"
cd "$app"
env -u INDIGOLOGD_HOME -u INDIGOLOGD_BIN "$prefix/bin/indigologd" elevator.pl --trace trace.jsonl \
  --log-level debug 2>log.txt || fail "installed daemon failed: $(tail -3 log.txt)"
grep -q "Prolog sources in $prefix/share/indigologd/prolog" log.txt ||
  fail "the installed daemon did not use its installed Prolog: $(grep 'Prolog sources' log.txt)"
grep -q '"kind":"end".*"status":"final"' trace.jsonl || fail "no final end record"

# A legacy main file whose device (indigolog-elevator) is found beside the installed daemon.
cp "$prefix/share/indigologd/domains/elevator/main_swi.pl" "$app/"
env -u INDIGOLOGD_HOME -u INDIGOLOGD_BIN timeout 60 "$prefix/bin/indigologd" main_swi.pl \
  --controller 4 --trace device.jsonl 2>device-log.txt || fail "main file failed: $(tail -3 device-log.txt)"
grep -q '"kind":"action".*"device":"elevator"' device.jsonl || fail "no action ran on the installed device"

"$prefix/bin/indigologd" --version | grep -Eq '^indigologd [0-9.]+ \(commit [0-9a-f]+|unknown, SWI-Prolog 9\.' ||
  fail "--version: $("$prefix/bin/indigologd" --version)"
pass "installed tree runs from anywhere"
