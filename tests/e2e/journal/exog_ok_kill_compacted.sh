#!/usr/bin/env bash
# Issue 15, compaction: exog_ok_kill.sh with a snapshot every 4 journal
# records. An event answered `ok` may be waiting in the queue when the
# journal is compacted: its record is kept through every compaction until
# it enters the history, so it is still served after the resume, once.
JOURNAL_ARGS="--journal-compact 4" exec bash "$(dirname "$0")/exog_ok_kill.sh"
