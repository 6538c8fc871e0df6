#!/usr/bin/env bash
# expect.sh EXIT REGEX -- COMMAND...   (run in a fresh temporary directory)
# Passes if COMMAND exits with EXIT, its stderr is one line matching REGEX (for
# EXIT != 0), and it left no file behind in the working directory (no partial output;
# KEEP_OUTPUT=1 skips that check, for a completed run that exits non-zero by --strict).
set -u
want=$1 regex=$2
shift 2
[ "$1" = "--" ] && shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$@" >stdout.txt 2>stderr.txt
got=$?
fail() { echo "FAIL: $*"; echo "--- stdout"; cat stdout.txt; echo "--- stderr"; cat stderr.txt; exit 1; }
[ "$got" = "$want" ] || fail "exit code $got, expected $want"
if [ "$want" != 0 ]; then
  lines=$(grep -vc '^rnsim: warning:' stderr.txt)
  [ "$lines" = 1 ] || fail "expected one error line on stderr, got $lines"
  grep -v '^rnsim: warning:' stderr.txt | grep -Eq -- "$regex" || fail "stderr does not match /$regex/"
  if [ "${KEEP_OUTPUT:-0}" != 1 ]; then
    left=$(ls -A | grep -vE '^(stdout|stderr)\.txt$' || true)
    [ -z "$left" ] || fail "left files behind: $left"
  fi
else
  cat stdout.txt stderr.txt | grep -Eq -- "$regex" || fail "output does not match /$regex/"
fi
echo "ok"
