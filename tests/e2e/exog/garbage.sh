#!/usr/bin/env bash
# Hostile or broken input on the exogenous port: every case gets its error
# reply (or, over a limit, an error reply and the connection closed), the
# daemon keeps serving after each, and nothing of it enters the history.
source "$(dirname "$0")/lib/port.sh"

start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl"

# expect_reply NAME PATTERN FILE: one connection fed FILE answers a line
# matching PATTERN (a grep -E regex) and the daemon still serves.
expect_reply() {
    local replies
    replies=$(send_file "$3") || true
    echo "$replies" | grep -Eq "$2" || fail "$1: no reply matching /$2/, got: $(echo "$replies" | head -c 300)"
    expect_serving
}
case_file() {  # case_file NAME PRINTF-TEXT: writes $WORK/NAME
    printf "$2" >"$WORK/$1"
    echo "$WORK/$1"
}
python_file() {  # python_file NAME PYTHON-EXPR (bytes): writes $WORK/NAME
    python3 -c "import sys; sys.stdout.buffer.write($2)" >"$WORK/$1"
    echo "$WORK/$1"
}

expect_reply "unterminated quote" '^error Syntax error: .*quoted' "$(case_file quote "msg('abc\n")"
expect_reply "unterminated string" '^error Syntax error' "$(case_file string 'on("abc\n')"
expect_reply "unbalanced" '^error Syntax error' "$(case_file unbalanced 'on(3\n')"
expect_reply "variable" '^error variables are not accepted: X$' "$(case_file var 'on(X).\n')"
expect_reply "anonymous variable" '^error variables are not accepted$' "$(case_file anon 'on(_).\n')"
expect_reply "cyclic-looking" '^error variables are not accepted: X$' "$(case_file cyclic 'X = f(X).\n')"
expect_reply "cyclic substitution" '^error variables are not accepted: X$' \
    "$(case_file cyclic2 '@(X, [X = on(X)]).\n')"
expect_reply "directive halt is data" '^error not an exogenous action: :-halt$' \
    "$(case_file directive ':- halt.\n')"
expect_reply "halt with argument" '^error not an exogenous action: halt\(0\)$' \
    "$(case_file halt0 'halt(0).\n')"
expect_reply "two terms" '^error one term per line' "$(case_file two 'on(1). on(2).\n')"
expect_reply "quasi quotation" '^error quasi quotations are not accepted$' \
    "$(case_file qq '{|html||<b>x</b>|}\n')"
expect_reply "empty line" '^error empty line$' "$(case_file empty '\n')"
expect_reply "JSON without exog" '^error JSON line must be' "$(case_file json '{"exog": 42}\n')"
expect_reply "NUL bytes" '^error ' "$(python_file nul 'b"on(\0\0)\n"')"
expect_reply "invalid UTF-8" '^error line is not valid UTF-8$' "$(python_file utf8 'b"on(\xff\xfe)\n"')"
expect_reply "deep nesting" '^error term nested too deep' \
    "$(python_file deep 'b"f(" * 20000 + b"x" + b")" * 20000 + b"\n"')"
expect_reply "deep operator chain" '^error term nested too deep' \
    "$(python_file chain 'b"a:" * 20000 + b"b\n"')"
expect_reply "deep lists" '^error term nested too deep' \
    "$(python_file lists 'b"[" * 30000 + b"\n"')"
expect_reply "over-long line" '^error line too long' \
    "$(python_file long 'b"f(" * 100000 + b"\n"')"
expect_reply "10 MB line" '^error line too long' "$(python_file huge 'b"a" * (10 * 1024 * 1024) + b"\n"')"
expect_reply "10 MB without newline" '^error line too long' "$(python_file huge2 'b"on(" * (3 * 1024 * 1024)')"

# Random binary: each line is answered or the connection is closed; either
# way nc returns and the daemon goes on.
head -c 65536 /dev/urandom >"$WORK/random"
timeout 20 nc -N 127.0.0.1 "$PORT" <"$WORK/random" >/dev/null || true
expect_serving

# Lines after an error on the same connection are still served.
replies=$(send "on(X)\n'oops\non(2)\n")
expect_eq "recovery on one connection" "ok on(2)" "$(echo "$replies" | tail -n 1)"

stop_daemon_with_halt
terms=$(exog_terms | sort -u | tr '\n' ' ')
expect_eq "only valid events in the history" "halt on(2) ping " "$terms"
echo "PASS garbage"
