#!/usr/bin/env bash
# A small sweep gives byte-identical CSVs with -j 1 and -j 2, and two shards merged
# give the same CSV and summary as the unsharded run.
set -euo pipefail
rnsim=$1 sweep=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$rnsim" sweep "$sweep" -j 1 -q -o "$d/j1.csv" --summary "$d/j1.txt"
"$rnsim" sweep "$sweep" -j 2 -q -o "$d/j2.csv" --summary "$d/j2.txt"
cmp "$d/j1.csv" "$d/j2.csv"
cmp "$d/j1.txt" "$d/j2.txt"
"$rnsim" sweep "$sweep" -j 2 -q --shard 1/3 -o "$d/s1.csv"
"$rnsim" sweep "$sweep" -j 1 -q --shard 2/3 -o "$d/s2.csv"
"$rnsim" sweep "$sweep" -j 2 -q --shard 3/3 -o "$d/s3.csv"
"$rnsim" sweep-merge --sweep "$sweep" -o "$d/merged.csv" --summary "$d/merged.txt" "$d/s3.csv" "$d/s1.csv" "$d/s2.csv" >/dev/null
cmp "$d/j1.csv" "$d/merged.csv"
cmp "$d/j1.txt" "$d/merged.txt"
rows=$(($(wc -l < "$d/j1.csv") - 1))
[ "$rows" = 40 ] || { echo "expected 40 cases, got $rows"; exit 1; }
# a missing shard is an error
if "$rnsim" sweep-merge --sweep "$sweep" -o "$d/bad.csv" "$d/s1.csv" "$d/s2.csv" 2>"$d/err.txt"; then
  echo "merge with a missing shard succeeded"; exit 1
fi
grep -q "a shard is missing" "$d/err.txt"
[ ! -e "$d/bad.csv" ]
echo "sweep determinism ok: $rows cases"
