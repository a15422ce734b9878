#!/usr/bin/env bash
# Fails when a tracked file names a package archive: a Debian or Ubuntu archive host
# (deb.debian.org, security.debian.org, ftp.<cc>.debian.org, archive.ubuntu.com, ...) or an
# apt source entry with an address in it ("URIs: http://...", "deb http://..."). scripts/deps
# derives its deb-src entry from the machine's own apt sources (scripts/lib/apt-sources.sh),
# so the project needs no archive's address; a copy of one goes stale or points a machine at
# an archive it was not set up to use.
#
#   tests/repo/no_archive_hosts.sh [REPO]     exit 0 clean, 1 hits (listed), 77 not a git checkout
#   tests/repo/no_archive_hosts.sh --self-test   the check catches the lines it is meant to
set -uo pipefail
# shellcheck source-path=SCRIPTDIR source=lib/planted_lines.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib/planted_lines.sh"

this=tests/repo/no_archive_hosts.sh
patterns=(
  '(^|[^A-Za-z0-9_.-])(deb|security|snapshot|httpredir|cdn-fastly\.deb|ftp|ftp\.[a-z]{2}|mirrors?)\.debian\.org'
  '(^|[^A-Za-z0-9_.-])([a-z]{2}\.)?(archive|security|ports)\.ubuntu\.com'
  '^[[:space:]#"'"'"']*URIs:[[:space:]]*[a-z+]+:/'
  '(^|[^A-Za-z0-9_-])deb(-src)?[[:space:]]+(\[[^]]*\][[:space:]]+)?[a-z+]+://'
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
  if [[ -n "$hits" ]]; then
    echo "FAILED: $(wc -l <<<"$hits") line(s) of tracked files name a package archive."
    echo "Derive the entry from the machine's apt sources (scripts/lib/apt-sources.sh) instead:"
    sed 's/^/  /' <<<"$hits"
    return 1
  fi
  echo "ok: no tracked file of $top names a package archive"
  return 0
}

self_test() {
  # The line of scripts/deps before it read the machine's sources, and its kin: each must be caught.
  # shellcheck disable=SC2034  # both arrays are read by name (planted_lines.sh)
  local bad=(
    '      "Types: deb-src" "URIs: http://deb.debian.org/debian" "Suites: bookworm" "Components: main" \'
    'URIs: https://mirror.example.net/debian'
    'deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://security.debian.org/debian-security bookworm-security main'
    'echo "deb-src http://mirror.example.net/debian bookworm main" >> /etc/apt/sources.list'
    'the archive at ftp.de.debian.org'
    'deb http://archive.ubuntu.com/ubuntu jammy main'
  )
  # shellcheck disable=SC2034
  local good=(
    'stanza=$(debian_src_stanza) || exit 1'
    'printf "URIs: %s\n" "$uri"'
    'Types: deb-src'
    '# Debian 12 (bookworm): apt-get source openfoam'
    'see https://www.openfoam.com and https://cmake.org/cmake/help/latest/'
    'python3-vtk9 (a debian package)'
  )
  planted_lines_self_test lines good bad
}

if [[ "${1:-}" == "--self-test" ]]; then self_test; exit $?; fi
check "${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
exit $?
