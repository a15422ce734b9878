#!/usr/bin/env bash
# Fails when a tracked file names a path outside the repository that a user's clone does not
# have: an absolute path into a workplace's top folders (/work/, /home/, /tmp/, /root/, /mnt/,
# /media/, /scratch/, /Users/, /var/tmp/), a path up into a folder beside the checkout
# (../shared), or a citation of the restated method by its old name instead of docs/method.md.
# System paths (/usr/bin/python3, /usr/share/openfoam, ...) are not flagged.
#
#   tests/repo/no_outside_paths.sh [REPO]     exit 0 clean, 1 hits (listed), 77 not a git checkout
#   tests/repo/no_outside_paths.sh --self-test   the check catches the paths it is meant to
set -uo pipefail
# shellcheck source-path=SCRIPTDIR source=lib/planted_lines.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib/planted_lines.sh"

this=tests/repo/no_outside_paths.sh
patterns=(
  '(^|[^A-Za-z0-9_.~$}-])/(work|home|tmp|root|mnt|media|scratch|Users|var/tmp)/'
  '\.\./+shared([/"'"'"'` ]|$)'
  '(^|[^A-Za-z0-9_])shared/(SPEC|DESIGN|seed|reference)'
  'SPEC(\.md| §| eq)'
)
# The allow-list: "path<TAB>ERE on the line<TAB>why". Keep it short.
allow=(
)

check() {
  local repo=$1
  if ! command -v git >/dev/null 2>&1; then
    echo "SKIPPED: git is not installed, so the tracked files cannot be listed"; return 77
  fi
  local top
  top=$(git -C "$repo" rev-parse --show-toplevel 2>/dev/null) || top=""
  if [[ -z "$top" || "$(cd "$top" && pwd -P)" != "$(cd "$repo" && pwd -P)" ]]; then
    echo "SKIPPED: $repo is not a git checkout (a source archive?): no tracked files to check"; return 77
  fi
  local args=() p
  for p in "${patterns[@]}"; do args+=(-e "$p"); done
  local hits
  hits=$(git -C "$repo" grep -n -I -E "${args[@]}" -- . ":(exclude)$this") || true
  local out=() line file rest a apath are why ok
  while IFS= read -r line; do
    [[ -z "$line" ]] && continue
    file=${line%%:*}; rest=${line#*:}; rest=${rest#*:}
    ok=0
    for a in "${allow[@]}"; do
      IFS=$'\t' read -r apath are why <<<"$a"
      if [[ "$file" == "$apath" ]] && grep -qE -- "$are" <<<"$rest"; then ok=1; fi
    done
    ((ok)) || out+=("$line")
  done <<<"$hits"
  if ((${#out[@]})); then
    echo "FAILED: ${#out[@]} line(s) of tracked files name a path a user's clone does not have."
    echo "Keep the file in the repository and name it by a path relative to it (references:"
    echo "compare/lines/refs/; the method: docs/method.md, 'method §n', 'method eq. (n)'):"
    printf '  %s\n' "${out[@]}"
    return 1
  fi
  echo "ok: no tracked file of $top names a path outside the repository"
  echo "(patterns: ${patterns[*]}; allowed: ${#allow[@]} line pattern(s))"
  return 0
}

self_test() {
  # The lines before issue 14: each must be caught.
  # shellcheck disable=SC2034  # both arrays are read by name (planted_lines.sh)
  local bad=(
    'file = "/work/shared/reference/wes_upper_nappe_Hd1.csv"'
    '  const fs::path wes = "/home/user/data/nappe.csv";'
    'see [the method](../shared/SPEC.md)'
    '// SPEC §4, solid walls'
    'A scratch file in /tmp/run42/out.csv'
  )
  # shellcheck disable=SC2034
  local good=(
    'file = "refs/wes_upper_nappe_Hd1.csv"'
    'export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}'
    '#!/usr/bin/python3'
    'results/tmp/x and foamCases/ogee45_H100/constant — relative paths'
    'struct ReferenceSpec spec; // method §4'
  )
  planted_lines_self_test paths good bad
}

if [[ "${1:-}" == "--self-test" ]]; then self_test; exit $?; fi
check "${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
exit $?
