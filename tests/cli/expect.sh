#!/usr/bin/env bash
# Runs a command and checks how it ended, for CTest CLI cases.
# usage: expect.sh [--status N] [--stderr REGEX] [--no-stderr] [--one-line] [--stdout REGEX] [--absent PATH]...
#                  [--exists PATH]... -- COMMAND...
# --absent also checks that no temporary sibling (".NAME.tmp.*") of PATH is left behind.
set -u
status=0 stderr_re="" stdout_re="" one_line=0 no_stderr=0 absent=() exists=()
while [ $# -gt 0 ]; do
  case "$1" in
    --status) status=$2; shift 2 ;;
    --stderr) stderr_re=$2; shift 2 ;;
    --stdout) stdout_re=$2; shift 2 ;;
    --one-line) one_line=1; shift ;;
    --no-stderr) no_stderr=1; shift ;;
    --absent) absent+=("$2"); shift 2 ;;
    --exists) exists+=("$2"); shift 2 ;;
    --) shift; break ;;
    *) echo "expect.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
for p in "${absent[@]}"; do rm -f "$p"; done
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
rc=$?
fail=0
say() { echo "FAIL: $*"; fail=1; }
[ "$rc" -eq "$status" ] || say "exit status $rc, expected $status"
if [ -n "$stderr_re" ] && ! grep -Eq -- "$stderr_re" "$err"; then say "stderr does not match /$stderr_re/"; fi
if [ -n "$stdout_re" ] && ! grep -Eq -- "$stdout_re" "$out"; then say "stdout does not match /$stdout_re/"; fi
if [ "$one_line" -eq 1 ] && [ "$(wc -l <"$err")" -ne 1 ]; then say "stderr has $(wc -l <"$err") lines, expected 1"; fi
if [ "$no_stderr" -eq 1 ] && [ -s "$err" ]; then say "stderr is not empty"; fi
for p in "${absent[@]}"; do
  [ -e "$p" ] && say "$p exists but should not"
  d=$(dirname "$p") b=$(basename "$p")
  ls -a "$d" 2>/dev/null | grep -q "^\.$b\.tmp\." && say "a temporary file of $p was left in $d"
done
for p in "${exists[@]}"; do [ -s "$p" ] || say "$p was not written"; done
if [ "$fail" -ne 0 ]; then
  echo "--- command: $*"; echo "--- stdout:"; head -c 2000 "$out"; echo "--- stderr:"; head -c 2000 "$err"
  exit 1
fi
exit 0
