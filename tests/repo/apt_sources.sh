#!/usr/bin/env bash
# scripts/lib/apt-sources.sh, which scripts/deps uses to add the deb-src entry for
# `apt-get source openfoam`: on apt folders made here (deb822 and one-line entries, the
# Debian one among others), the stanza it derives has the Debian entry's URIs, suites,
# components and keyring, and it finds an existing deb-src entry. Under every awk the machine
# has (gawk, mawk: Debian's default), since the functions call plain `awk`.
#
#   tests/repo/apt_sources.sh [REPO]     exit 0 passed, 1 failed (the case and its output)
set -uo pipefail

repo=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
# shellcheck source-path=SCRIPTDIR source=../../scripts/lib/apt-sources.sh
source "$repo/scripts/lib/apt-sources.sh" || { echo "FAILED: cannot source scripts/lib/apt-sources.sh"; exit 1; }

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
# Addresses are made up and built at run time, so no line here reads as an apt entry
# (tests/repo/no_archive_hosts.sh).
scheme=http
main_uri="$scheme://archive.invalid/debian"
sec_uri="$scheme://archive.invalid/debian-security"
other_uri="$scheme://other.invalid/apt"
key=/usr/share/keyrings/debian-archive-keyring.gpg

failures=0
expect() {  # expect NAME WANT GOT
  if [[ "$2" != "$3" ]]; then
    echo "FAILED ($awk_name): $1"; echo "  want:"; sed 's/^/    /' <<<"$2"; echo "  got:"; sed 's/^/    /' <<<"$3"
    failures=$((failures + 1))
  fi
}
stanza() {  # stanza URIS SUITES COMPONENTS [SIGNED-BY]
  printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: %s\n' "$1" "$2" "$3"
  [[ -z ${4:-} ]] || printf 'Signed-By: %s\n' "$4"
}
new_dir() { local d; d=$(mktemp -d "$tmp/apt.XXXXXX"); mkdir "$d/sources.list.d"; echo "$d"; }

run_cases() {
  local d got

  # The image's form: deb822, another vendor's entry first by name, the security entry after
  # the main one, files apt does not read left aside.
  d=$(new_dir)
  printf 'Types: deb\nURIs: %s\nSuites: nodistro\nComponents: main\nSigned-By: /usr/share/keyrings/other.gpg\n' \
    "$other_uri" >"$d/sources.list.d/a-other.sources"
  printf 'Types: deb\nURIs: %s\nSuites: bookworm\nComponents: main\n' "$other_uri" \
    >"$d/sources.list.d/0-off.sources.disabled"
  printf 'Types: deb\n# a comment\nURIs: %s\nSuites: bookworm bookworm-updates\nComponents: main\nSigned-By: %s\n\nTypes: deb\nURIs: %s\nSuites: bookworm-security\nComponents: main\nSigned-By: %s\n' \
    "$main_uri" "$key" "$sec_uri" "$key" >"$d/sources.list.d/debian.sources"
  got=$(debian_src_stanza "$d" bookworm); expect "deb822: the Debian entry" \
    "$(stanza "$main_uri" "bookworm bookworm-updates" main "$key")" "$got"
  got=$(debian_src_stanza "$d" bookworm-security); expect "deb822: another suite" \
    "$(stanza "$sec_uri" bookworm-security main "$key")" "$got"
  debian_src_stanza "$d" trixie >/dev/null; expect "deb822: no entry of the suite: exit 1" 1 $?
  have_deb_src "$d"; expect "deb822: no deb-src yet" 1 $?
  printf 'Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\n' "$main_uri" >"$d/sources.list.d/src.sources"
  have_deb_src "$d"; expect "deb822: a deb-src entry found" 0 $?

  # deb822 details: keys in any case, Enabled: no skipped, both types in one stanza, a key
  # inline on continuation lines kept as it is.
  d=$(new_dir)
  printf 'Types: deb\nURIs: %s\nSuites: bookworm\nComponents: main\nEnabled: no\n\ntypes: deb deb-src\nuris: %s\nsuites: bookworm\ncomponents: main contrib non-free-firmware\nsigned-by:\n -----BEGIN PGP PUBLIC KEY BLOCK-----\n .\n abc\n -----END PGP PUBLIC KEY BLOCK-----\n' \
    "$other_uri" "$main_uri" >"$d/sources.list.d/debian.sources"
  got=$(debian_src_stanza "$d" bookworm); expect "deb822: lower-case keys, Enabled: no, inline key" \
    "$(printf 'Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main contrib non-free-firmware\nSigned-By:\n -----BEGIN PGP PUBLIC KEY BLOCK-----\n .\n abc\n -----END PGP PUBLIC KEY BLOCK-----' "$main_uri")" "$got"
  have_deb_src "$d"; expect "deb822: 'Types: deb deb-src' is a deb-src entry" 0 $?

  # One-line form in sources.list: options, comments, the suite matched as a word; read
  # before sources.list.d.
  d=$(new_dir)
  printf '# deb %s bookworm main\ndeb [arch=amd64 signed-by=%s] %s bookworm-updates main\ndeb [ signed-by=%s ] %s bookworm main contrib # trailing\n' \
    "$other_uri" "$key" "$main_uri" "$key" "$main_uri" >"$d/sources.list"
  printf 'Types: deb\nURIs: %s\nSuites: bookworm\nComponents: main\n' "$other_uri" >"$d/sources.list.d/z.sources"
  got=$(debian_src_stanza "$d" bookworm); expect "one-line: options and comments" \
    "$(stanza "$main_uri" bookworm "main contrib" "$key")" "$got"
  have_deb_src "$d"; expect "one-line: a commented entry is no deb-src" 1 $?

  # One-line without signed-by (the keyring in trusted.gpg.d), in sources.list.d/*.list;
  # an entry without main is passed over.
  d=$(new_dir)
  printf 'deb %s bookworm contrib\ndeb %s bookworm main\ndeb-src %s bookworm main\n' "$other_uri" "$main_uri" "$main_uri" \
    >"$d/sources.list.d/debian.list"
  got=$(debian_src_stanza "$d" bookworm); expect "one-line: no signed-by, components without main skipped" \
    "$(stanza "$main_uri" bookworm main)" "$got"
  have_deb_src "$d"; expect "one-line: a deb-src line found" 0 $?

  # Nothing configured.
  d=$(new_dir)
  got=$(debian_src_stanza "$d" bookworm); expect "empty folder: exit 1" 1 $?
  expect "empty folder: prints nothing" "" "$got"
  rmdir "$d/sources.list.d"
  have_deb_src "$d"; expect "no sources.list.d: no deb-src" 1 $?
}

awks=()
for a in gawk mawk original-awk busybox; do
  p=$(command -v "$a") || continue
  [[ $a == busybox ]] && { "$p" awk 'BEGIN{}' 2>/dev/null || continue; }
  awks+=("$a")
done
[[ ${#awks[@]} -gt 0 ]] || awks=(awk)
for awk_name in "${awks[@]}"; do
  bin="$tmp/bin-$awk_name"; mkdir -p "$bin"
  if [[ $awk_name == busybox ]]; then
    printf '#!/bin/sh\nexec busybox awk "$@"\n' >"$bin/awk"; chmod +x "$bin/awk"
  elif [[ $awk_name != awk ]]; then
    ln -s "$(command -v "$awk_name")" "$bin/awk"
  fi
  PATH="$bin:$PATH" run_cases
done
if ((failures)); then echo "FAILED: $failures case(s)"; exit 1; fi
echo "ok: scripts/lib/apt-sources.sh derives the Debian entry's deb-src twin (awk: ${awks[*]})"
