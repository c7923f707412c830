#!/usr/bin/env bash
# Issue 15, compaction: count_kill.sh with a snapshot every 6 journal
# records, so that most kills land after a compaction (or during one) and
# most resumes restore a snapshot and replay only what followed it: still
# every action executed exactly once, count = 40 at the end.
JOURNAL_ARGS="--journal-compact 6" exec bash "$(dirname "$0")/count_kill.sh"
