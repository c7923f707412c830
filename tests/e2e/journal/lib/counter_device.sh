#!/usr/bin/env bash
# A device for the journal tests (2002-2015 framing, over bash's /dev/tcp):
# records every step(K), left(K), right(K) it executes in LOG, one line each, before it
# answers; answers seen(K) with yes when LOG has step(K), else no (the
# journal's probe after a crash). DELAY seconds per action, so that a
# SIGKILL often finds an action in flight.
#   counter_device.sh HOST PORT LOG PIDFILE DELAY
host=$1 port=$2 log=$3 pidfile=$4 delay=${5:-0}
echo $$ > "$pidfile"
exec 3<>"/dev/tcp/$host/$port" || exit 1
while IFS= read -r line <&3; do
  case "$line" in
    *terminate*) exit 0 ;;
  esac
  # [Sender, [execute, N, Type, Code]].
  if [[ $line =~ execute,\ *([0-9]+),\ *[^,]*,\ *(.*)\]\]\.\ *$ ]]; then
    n=${BASH_REMATCH[1]} code=${BASH_REMATCH[2]}
    [ "$delay" != 0 ] && sleep "$delay"
    case "$code" in
      step\(*|left\(*|right\(*)
        echo "$code" >> "$log"
        outcome=ok ;;
      seen\(*)
        k=${code#seen(}; k=${k%)}
        if grep -qxE "(step|left|right)\($k\)" "$log" 2>/dev/null; then outcome=yes; else outcome=no; fi ;;
      *) outcome=ok ;;
    esac
    printf '[counter, [sensing, %s, %s]].\n' "$n" "$outcome" >&3
  fi
done
