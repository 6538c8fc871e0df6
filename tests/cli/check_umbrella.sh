#!/usr/bin/env bash
# rnsim/rnsim.hpp includes every public header (foundation issue, defect 7).
set -eu
inc=$1
missing=0
for h in $(cd "$inc" && find rnsim -name '*.hpp' ! -name rnsim.hpp ! -name model_impl.hpp | sort); do
  grep -q "#include \"$h\"" "$inc/rnsim/rnsim.hpp" || { echo "rnsim/rnsim.hpp does not include $h"; missing=1; }
done
[ $missing = 0 ] && echo ok
