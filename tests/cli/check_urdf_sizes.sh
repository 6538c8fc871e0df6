#!/usr/bin/env bash
# Hostile URDF sizes (reliability issue): 50,000 nested elements are refused before TinyXML
# (which recursed into a stack overflow); a 20,000-link chain is refused by the body limit
# (dense Data would need tens of GB) within seconds; a 2,000-link chain loads in seconds
# (the model builder is O(n log n) apart from the support lists).
set -u
rnsim=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
python3 - "$d" <<'PY'
import sys
d = sys.argv[1]
open(f"{d}/deep.urdf", "w").write('<robot name="x">' + "<a>" * 50000 + "</a>" * 50000 + "</robot>")
def chain(n, path, sep="\n"):
    parts = ['<robot name="chain">', '<link name="base"><inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>']
    prev = "base"
    for i in range(n):
        parts.append(f'<joint name="j{i}" type="revolute"><parent link="{prev}"/><child link="l{i}"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>')
        parts.append(f'<link name="l{i}"><inertial><origin xyz="0.05 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>')
        prev = f"l{i}"
    open(path, "w").write(sep.join(parts + ["</robot>"]))
chain(2000, f"{d}/c2000.urdf")
chain(20000, f"{d}/c20000.urdf")
chain(20000, f"{d}/c20000_one_line.urdf", sep="")  # line numbers counted per element were O(n^2)
PY
"$rnsim" model "$d/deep.urdf" 2>"$d/err" >/dev/null; rc=$?
[ $rc = 3 ] && grep -q "elements nested deeper than 256 levels" "$d/err" || { echo "deep: exit $rc: $(cat "$d/err")"; exit 1; }
start=$(date +%s)
"$rnsim" model "$d/c20000.urdf" 2>"$d/err" >/dev/null; rc=$?
[ $rc = 3 ] && grep -q "20001 bodies, more than 5000" "$d/err" || { echo "c20000: exit $rc: $(cat "$d/err")"; exit 1; }
"$rnsim" model "$d/c20000_one_line.urdf" 2>"$d/err" >/dev/null; rc=$?
[ $rc = 3 ] && grep -q "20001 bodies, more than 5000" "$d/err" || { echo "c20000_one_line: exit $rc: $(cat "$d/err")"; exit 1; }
"$rnsim" model "$d/c2000.urdf" >/dev/null || { echo "c2000 failed"; exit 1; }
el=$(($(date +%s) - start))
[ $el -lt 30 ] || { echo "2 x 20,000 + 2,000 links took $el s"; exit 1; }
echo "ok ($el s)"
