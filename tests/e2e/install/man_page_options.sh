#!/usr/bin/env bash
# Every option `indigologd --help` lists is described in the man page, and
# every document the README or --help names exists in the repository.
source "$(dirname "$0")/../lib/common.sh"
man_page="$SOURCE_DIR/docs/indigologd.1"
options=$("$INDIGOLOGD" --help | grep -oE -- '--[a-z][a-z-]+' | sort -u)
[ -n "$options" ] || fail "no options in --help"
for option in $options; do
  escaped=$(sed 's/-/\\\\-/g' <<<"$option")
  grep -q -- "$escaped\|$option" "$man_page" || fail "the man page does not describe $option"
done
for doc in $( { grep -oE '\(docs/[A-Za-z0-9_./-]+\)' "$SOURCE_DIR/README.md" | tr -d '()';
                "$INDIGOLOGD" --help | grep -oE 'docs/[A-Za-z0-9_./-]+[A-Za-z0-9]'; } | sort -u); do
  [ -e "$SOURCE_DIR/$doc" ] || fail "named but missing: $doc"
done
pass "man page covers $(wc -w <<<"$options") options; named documents exist"
