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
  local tmp rc
  tmp=$(mktemp -d) || return 1
  trap 'rm -rf "$tmp"' RETURN
  git -C "$tmp" init -q && git -C "$tmp" config user.email t@t && git -C "$tmp" config user.name t
  # The lines before issue 14: each must be caught.
  local bad=(
    'file = "/work/shared/reference/wes_upper_nappe_Hd1.csv"'
    '  const fs::path wes = "/home/user/data/nappe.csv";'
    'see [the method](../shared/SPEC.md)'
    '// SPEC §4, solid walls'
    'A scratch file in /tmp/run42/out.csv'
  )
  local good=(
    'file = "refs/wes_upper_nappe_Hd1.csv"'
    'export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}'
    '#!/usr/bin/python3'
    'results/tmp/x and foamCases/ogee45_H100/constant — relative paths'
    'struct ReferenceSpec spec; // method §4'
  )
  local i
  printf '%s\n' "${good[@]}" >"$tmp/good.txt"
  git -C "$tmp" add good.txt
  check "$tmp" >/dev/null; rc=$?
  [[ $rc -eq 0 ]] || { echo "self-test FAILED: clean lines flagged (exit $rc)"; check "$tmp"; return 1; }
  for i in "${!bad[@]}"; do
    printf '%s\n' "${bad[$i]}" >"$tmp/bad$i.txt"
    git -C "$tmp" add "bad$i.txt"
  done
  local report
  report=$(check "$tmp"); rc=$?
  [[ $rc -eq 1 ]] || { echo "self-test FAILED: exit $rc on the planted paths"; echo "$report"; return 1; }
  for i in "${!bad[@]}"; do
    grep -q "bad$i.txt:1:" <<<"$report" || { echo "self-test FAILED: not caught: ${bad[$i]}"; return 1; }
  done
  rm -rf "$tmp/notgit" && mkdir "$tmp/notgit"
  check "$tmp/notgit" >/dev/null; rc=$?
  [[ $rc -eq 77 ]] || { echo "self-test FAILED: a folder inside a checkout but not its top gave exit $rc, not 77"; return 1; }
  echo "ok: the check catches all ${#bad[@]} planted paths, passes ${#good[@]} clean lines, skips a non-checkout"
}

if [[ "${1:-}" == "--self-test" ]]; then self_test; exit $?; fi
check "${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
exit $?
