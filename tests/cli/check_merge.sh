#!/usr/bin/env bash
# sweep-merge is strict (reliability issue): a shard cut mid-number, case ids '3abc' and
# -5, an unknown law, a shard of another sweep (other seed), a shard given twice or of
# another split, a missing row, a row in the wrong shard are errors naming the file and
# line, with no output written; a CRLF shard merges like the original.
set -uo pipefail
rnsim=$1 sweep=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$rnsim" sweep "$sweep" -q -j 2 --shard 1/2 -o "$d/s1.csv" || fail "shard 1"
"$rnsim" sweep "$sweep" -q -j 2 --shard 2/2 -o "$d/s2.csv" || fail "shard 2"
expect_error() {  # NAME REGEX SHARD...
  local name=$1 regex=$2
  shift 2
  if "$rnsim" sweep-merge --sweep "$sweep" -o "$d/out.csv" "$@" 2>"$d/err.txt" >/dev/null; then fail "$name: merged"; fi
  grep -Eq -- "$regex" "$d/err.txt" || fail "$name: $(cat "$d/err.txt")"
  [ ! -e "$d/out.csv" ] || fail "$name: wrote out.csv"
}
head -c $(($(wc -c < "$d/s2.csv") - 7)) "$d/s2.csv" > "$d/cut.csv"
expect_error cut "cut.csv:[0-9]+: the file ends in the middle of a row" "$d/s1.csv" "$d/cut.csv"
sed '2s/^[0-9]*,/3abc,/' "$d/s2.csv" > "$d/id.csv"
expect_error id "id.csv:2: case id '3abc' is not a whole number >= 0" "$d/s1.csv" "$d/id.csv"
sed '2s/^[0-9]*,/-5,/' "$d/s2.csv" > "$d/neg.csv"
expect_error negative "neg.csv:2: case id '-5' is not a whole number >= 0" "$d/s1.csv" "$d/neg.csv"
sed '2s/,split_ptp,/,bogus,/; 2s/,far_transpose,/,bogus,/' "$d/s2.csv" > "$d/law.csv"
expect_error law "law.csv:2: unknown law 'bogus'" "$d/s1.csv" "$d/law.csv"
sed 's/seed: 7/seed: 8/' "$sweep" > "$d/other.yaml"
sed -i "s#urdf: ../../../models/#urdf: $(cd "$(dirname "$sweep")/../../../models" && pwd)/#" "$d/other.yaml"
"$rnsim" sweep "$d/other.yaml" -q -j 2 --shard 2/2 -o "$d/o2.csv" || fail "other sweep"
expect_error other "o2.csv:2: a shard of another sweep" "$d/s1.csv" "$d/o2.csv"
# shard index: each shard once, all of one split, no case left out
expect_error twice "s1.csv:2: shard 1/2 again \(also .*s1.csv\)" "$d/s1.csv" "$d/s1.csv"
"$rnsim" sweep "$sweep" -q -j 2 --shard 2/3 -o "$d/t2.csv" || fail "shard 2/3"
expect_error split "t2.csv:2: shard 2/3 of a split into 3, .*s1.csv is of a split into 2" "$d/s1.csv" "$d/t2.csv"
sed '3d' "$d/s2.csv" > "$d/gap.csv"
expect_error gap "gap.csv:3: case 3 is missing \(this shard goes on with case 5\)" "$d/s1.csv" "$d/gap.csv"
sed '$d' "$d/s2.csv" > "$d/tail.csv"
expect_error tail "39 cases in the shards, the sweep has 40" "$d/s1.csv" "$d/tail.csv"
sed '2s/,1\/2$/,2\/2/' "$d/s1.csv" > "$d/moved.csv"
expect_error moved "moved.csv:2: case 0 does not belong to shard 2/2" "$d/moved.csv" "$d/s2.csv"
sed 's/$/\r/' "$d/s2.csv" > "$d/crlf.csv"
"$rnsim" sweep-merge --sweep "$sweep" -o "$d/a.csv" "$d/s1.csv" "$d/s2.csv" >/dev/null || fail "merge"
"$rnsim" sweep-merge --sweep "$sweep" -o "$d/b.csv" "$d/s1.csv" "$d/crlf.csv" >/dev/null || fail "CRLF merge"
cmp "$d/a.csv" "$d/b.csv" || fail "CRLF merge differs"
echo ok
