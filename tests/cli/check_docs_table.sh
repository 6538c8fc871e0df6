#!/usr/bin/env bash
# The controller table of docs/plan.md is exactly what `rnsim controllers` prints.
set -eu
rnsim=$1 doc=$2
want=$("$rnsim" controllers)
got=$(sed -n '/<!-- controllers:begin -->/,/<!-- controllers:end -->/p' "$doc" | sed '1d;$d')
if [ "$want" != "$got" ]; then
  echo "docs/plan.md's controller table differs from 'rnsim controllers' (regenerate it):"
  diff <(echo "$want") <(echo "$got") || true
  exit 1
fi
echo ok
