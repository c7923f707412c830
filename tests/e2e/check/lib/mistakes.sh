# Shared by tests/e2e/check: the coffee domain with one mistake made on
# purpose (sourced after ../lib/common.sh).
COFFEE=tests/e2e/check/domains/coffee.pl

# mistake NAME: writes $E2E_TMP/NAME.pl, the coffee domain broken one way.
mistake() {
  local out="$E2E_TMP/$1.pl"
  case "$1" in
    typo)      sed 's/give(ann), ?(served/giv(ann), ?(served/' "$COFFEE" ;;
    no_poss)   sed '/^poss(pick/d' "$COFFEE" ;;
    no_prim)   sed '/^prim_action(pick)/d' "$COFFEE" ;;
    pos)       sed 's/^poss(pick/pos(pick/' "$COFFEE" ;;
    no_fluent) sed 's/?(served(ann))/?(delivered(ann) = true)/' "$COFFEE" ;;
    *) fail "no mistake $1" ;;
  esac >"$out"
  grep -q . "$out" || fail "mistake $1 not written"
  cmp -s "$out" "$COFFEE" && fail "mistake $1 changed nothing"
  echo "$out"
}
