#!/usr/bin/env bash
# Fails when an include in src/wcmps points up. The layers, lowest first: geometry/, the
# top folder's base files (particles, kernel, neighbour search, operators, ...),
# physics/, boundaries/, case/, the solver (solver.*, solver_state.cpp), io/ (the writers),
# the run (run.*). A file may include its own layer and the layers below it; a new folder
# must be placed in the order below first.
#
#   tests/repo/include_layers.sh [REPO]       exit 0 clean, 1 upward includes (listed)
#   tests/repo/include_layers.sh --self-test  the check catches an upward include
set -uo pipefail

order=(geometry base physics boundaries case solver io run)

# The layer of a path below src/wcmps/.
layer() {
  case $1 in
    */*) echo "${1%%/*}" ;;
    solver.* | solver_state.cpp) echo solver ;;
    run.*) echo run ;;
    *) echo base ;;
  esac
}

rank() {
  local i
  for i in "${!order[@]}"; do [[ ${order[$i]} == "$1" ]] && { echo "$i"; return; }; done
  echo -1
}

check() {
  local src=$1/src/wcmps
  [[ -d $src ]] || { echo "FAILED: no $src"; return 1; }
  local out=() file rel from to target line
  while IFS= read -r file; do
    rel=${file#"$src"/}
    from=$(layer "$rel")
    [[ $(rank "$from") -ge 0 ]] || out+=("$rel: folder '$from' has no place in the layer order")
    while IFS= read -r line; do
      target=${line#*\"wcmps/}; target=${target%%\"*}
      to=$(layer "$target")
      if [[ $(rank "$to") -lt 0 ]]; then
        out+=("$rel -> $target: folder '$to' has no place in the layer order")
      elif (($(rank "$to") > $(rank "$from"))); then
        out+=("$rel ($from) -> $target ($to)")
      fi
    done < <(grep -E '^[[:space:]]*#[[:space:]]*include[[:space:]]+"wcmps/' "$file")
  done < <(find "$src" -name '*.hpp' -o -name '*.cpp' | sort)
  if ((${#out[@]})); then
    echo "FAILED: ${#out[@]} include(s) in src/wcmps point up (layers, lowest first: ${order[*]}):"
    printf '  %s\n' "${out[@]}"
    return 1
  fi
  echo "ok: every include in src/wcmps points down or within its layer (${order[*]})"
  return 0
}

self_test() {
  local tmp
  tmp=$(mktemp -d) || return 1
  trap 'rm -rf "$tmp"' RETURN
  mkdir -p "$tmp/src/wcmps/case" "$tmp/src/wcmps/boundaries"
  printf '#include "wcmps/particles.hpp"\n#include "wcmps/boundaries/inflow.hpp"\n' >"$tmp/src/wcmps/case/case.hpp"
  printf '#include "wcmps/particles.hpp"\n' >"$tmp/src/wcmps/boundaries/inflow.hpp"
  check "$tmp" >/dev/null || { echo "FAILED: a clean tree was refused"; return 1; }
  printf '#include "wcmps/case/case.hpp"\n' >>"$tmp/src/wcmps/boundaries/inflow.hpp"
  if check "$tmp" >/dev/null; then echo "FAILED: boundaries/ -> case/ was not caught"; return 1; fi
  printf '#include "wcmps/solver.hpp"\n' >"$tmp/src/wcmps/boundaries/inflow.hpp"
  if check "$tmp" >/dev/null; then echo "FAILED: boundaries/ -> solver.hpp was not caught"; return 1; fi
  echo "ok: the check catches upward includes"
}

if [[ ${1:-} == --self-test ]]; then self_test; else check "${1:-.}"; fi
