#!/bin/bash
# Write, or check, the blockMeshDicts of the scene cases from the shared geometry module.
#
#   blockMeshDicts.sh WCMPS write [CASE...]   regenerate the committed files
#   blockMeshDicts.sh WCMPS check [CASE...]   diff them against what WCMPS writes now
#                                             (exit 1 and a unified diff when they differ)
#
# WCMPS is the driver (build/bin/wcmps). CASE defaults to every scene case below. For
# each case foamCases/CASE is paired with mpsCases/CASE.toml and three levels are written:
#   system/blockMeshDict         medium: the scene's [mesh] cell_size (= the MPS spacing)
#   system/blockMeshDict.coarse  2 x cell_size   (wcmps geometry ... --cell-size)
#   system/blockMeshDict.fine    cell_size / 2
# The mesh is one cell thick, the thickness equal to the cell size. damBreak has no [bed]
# and its blockMeshDicts are written by hand (see foamCases/README.md); it is not here.
set -u
here=$(cd "$(dirname "$(readlink -f "$0")")" && pwd)
foam=$(dirname "$here")
root=$(dirname "$foam")
cases_all="ogee45_H100 ogee45_H133 ogee45_Hd ogee60_H075 ogee60_H100 ogee60_H150 ogee60_Hd curvedBed_q1115 curvedBed_q0375
           ogee45_H050 ogee45_H075 ogee45_H150 ogee60_H050 ogee60_H133"

[ $# -ge 2 ] || { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
wcmps=$1; mode=$2; shift 2
[ -x "$wcmps" ] || { echo "blockMeshDicts.sh: no executable driver at '$wcmps'" >&2; exit 2; }
case $mode in write|check) ;; *) echo "blockMeshDicts.sh: mode must be write or check" >&2; exit 2;; esac
cases=${*:-$cases_all}

# cell_size of the [mesh] table of a scene file
cellSize() {
    awk '/^\[/{t=$0} t=="[mesh]" && $1=="cell_size"{print $3; exit}' "$1"
}

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
status=0
for c in $cases; do
    toml=$root/mpsCases/$c.toml
    [ -f "$toml" ] || { echo "blockMeshDicts.sh: no scene file $toml" >&2; status=1; continue; }
    cs=$(cellSize "$toml")
    [ -n "$cs" ] || { echo "blockMeshDicts.sh: $toml has no [mesh] cell_size" >&2; status=1; continue; }
    coarse=$(awk -v h="$cs" 'BEGIN{printf "%.10g", 2*h}')
    fine=$(awk -v h="$cs" 'BEGIN{printf "%.10g", h/2}')
    for level in medium coarse fine; do
        case $level in
            medium) file=blockMeshDict;        args=() ;;
            coarse) file=blockMeshDict.coarse; args=(--cell-size "$coarse") ;;
            fine)   file=blockMeshDict.fine;   args=(--cell-size "$fine") ;;
        esac
        out=$tmp/$c.$file
        if ! (cd "$root" && "$wcmps" geometry "mpsCases/$c.toml" --blockmesh "${args[@]}") > "$out" 2> "$out.err"; then
            echo "blockMeshDicts.sh: '$wcmps geometry mpsCases/$c.toml --blockmesh ${args[*]}' failed:" >&2
            cat "$out.err" >&2; status=1; continue
        fi
        dest=$foam/$c/system/$file
        if [ "$mode" = write ]; then
            mkdir -p "$(dirname "$dest")" && cp "$out" "$dest" && echo "wrote $dest"
        elif [ ! -f "$dest" ]; then
            echo "MISSING $dest (run: foamCases/tools/blockMeshDicts.sh $wcmps write $c)"; status=1
        elif ! diff -q "$dest" "$out" > /dev/null; then
            echo "DIFFERS $dest from 'wcmps geometry mpsCases/$c.toml --blockmesh ${args[*]}':"
            diff -u "$dest" "$out" | head -40
            echo "(regenerate: foamCases/tools/blockMeshDicts.sh $wcmps write $c)"
            status=1
        else
            echo "same    $c/system/$file"
        fi
    done
done
exit $status
