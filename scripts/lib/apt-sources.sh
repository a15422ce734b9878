# shellcheck shell=bash
# Sourced by scripts/deps (bash): the machine's apt sources, read, not written.
#
#   have_deb_src [APT_DIR]
#     exit 0 when a deb-src entry is configured in APT_DIR (sources.list, sources.list.d/*.list
#     or *.sources).
#   debian_src_stanza [APT_DIR [CODENAME]]
#     prints a deb822 stanza "Types: deb-src" with the URIs, Suites, Components and Signed-By
#     of the first Debian binary entry already configured in APT_DIR whose suites hold CODENAME
#     and whose components hold main, in the order apt reads them (sources.list, then
#     sources.list.d/ by name; a *.sources file in deb822 form or a *.list file of one-line
#     entries). Exit 1, printing nothing, when there is none. So the source packages come from
#     the archive and keyring this machine already uses, and no file of the project names an
#     archive host.
#
# APT_DIR defaults to $WCMPS_APT_DIR, else /etc/apt; CODENAME to VERSION_CODENAME of
# /etc/os-release. Entries switched off (Enabled: no) and files apt does not read (other
# suffixes) are skipped.

_apt_source_files() {
  local dir=$1 f
  [[ -f $dir/sources.list ]] && printf '%s\n' "$dir/sources.list"
  for f in "$dir"/sources.list.d/*; do
    [[ -f $f && ( $f == *.list || $f == *.sources ) ]] && printf '%s\n' "$f"
  done
  return 0
}

have_deb_src() {
  local dir=${1:-${WCMPS_APT_DIR:-/etc/apt}} f
  while IFS= read -r f; do
    if [[ $f == *.sources ]]; then
      grep -qiE '^Types:.*(^|[[:space:]])deb-src([[:space:]]|$)' "$f" && return 0
    else
      grep -qE '^[[:space:]]*deb-src[[:space:]]' "$f" && return 0
    fi
  done < <(_apt_source_files "$dir")
  return 1
}

debian_src_stanza() {
  local dir=${1:-${WCMPS_APT_DIR:-/etc/apt}} codename=${2:-}
  if [[ -z $codename && -r /etc/os-release ]]; then
    codename=$(. /etc/os-release && printf '%s' "${VERSION_CODENAME:-}")
  fi
  [[ -n $codename ]] || return 1
  local f out
  while IFS= read -r f; do
    if [[ $f == *.sources ]]; then
      out=$(_deb822_stanza "$codename" "$f")
    else
      out=$(_one_line_stanza "$codename" "$f")
    fi
    if [[ -n $out ]]; then printf '%s\n' "$out"; return 0; fi
  done < <(_apt_source_files "$dir")
  return 1
}

# deb822: stanzas split by blank lines, "Key: value" fields (keys case-insensitive), a line
# starting with blank space continues the field above (an inline Signed-By key), '#' comments.
_deb822_stanza() {
  awk -v codename="$1" '
    function has(list, word,   n, a, i) {
      n = split(list, a, /[[:space:]]+/)
      for (i = 1; i <= n; i++) if (a[i] == word) return 1
      return 0
    }
    function field(name, k) {  # "Name: value", or "Name:" and its continuation lines
      print name (substr(raw[k], 1, 1) == "\n" ? ":" : ": ") raw[k]
    }
    function flush() {
      if (!done && has(tolower(flat["types"]), "deb") && tolower(flat["enabled"]) != "no" \
          && has(flat["suites"], codename) && has(flat["components"], "main") && flat["uris"] != "") {
        print "Types: deb-src"
        field("URIs", "uris"); field("Suites", "suites"); field("Components", "components")
        if (raw["signed-by"] != "") field("Signed-By", "signed-by")
        done = 1
      }
      delete flat; delete raw; key = ""
    }
    /^#/ { next }
    /^[[:space:]]*$/ { flush(); next }
    /^[[:space:]]/ {
      if (key != "") { raw[key] = raw[key] "\n" $0; flat[key] = flat[key] " " $0 }
      next
    }
    {
      i = index($0, ":"); if (i == 0) next
      key = tolower(substr($0, 1, i - 1))
      v = substr($0, i + 1); sub(/^[[:space:]]+/, "", v); sub(/[[:space:]]+$/, "", v)
      raw[key] = v; flat[key] = v
    }
    END { flush() }
  ' "$2"
}

# One-line form: "deb [opt=value ...] URI SUITE COMPONENT...", '#' comments.
_one_line_stanza() {
  awk -v codename="$1" '
    { sub(/#.*/, "") }
    $1 != "deb" { next }
    {
      line = $0; sub(/^[[:space:]]*deb[[:space:]]+/, "", line); signed = ""
      if (substr(line, 1, 1) == "[") {
        j = index(line, "]"); if (j == 0) next
        opts = substr(line, 2, j - 2); line = substr(line, j + 1)
        n = split(opts, o, /[[:space:]]+/)
        for (k = 1; k <= n; k++) if (tolower(o[k]) ~ /^signed-by=/) signed = substr(o[k], 11)
      }
      n = split(line, w, /[[:space:]]+/); m = 0
      for (k = 1; k <= n; k++) if (w[k] != "") f[++m] = w[k]
      if (m < 3 || f[2] != codename) next
      main = 0; comps = f[3]
      for (k = 3; k <= m; k++) { if (f[k] == "main") main = 1; if (k > 3) comps = comps " " f[k] }
      if (!main) next
      print "Types: deb-src"; print "URIs: " f[1]; print "Suites: " f[2]; print "Components: " comps
      if (signed != "") print "Signed-By: " signed
      exit
    }
  ' "$2"
}
