#!/bin/bash
# ctest driver for foamCases/ (see tests/foam/CMakeLists.txt). Every OpenFOAM step runs in a
# temporary copy of the case (with foamCases/tools beside it), never in the source tree.
#
#   foam_test.sh dicts FOAMCASES WCMPS      committed blockMeshDicts == 'wcmps geometry' now;
#                                           case parameters == mpsCases/*.toml
#   foam_test.sh mesh  FOAMCASES CASE [LEVELS]
#                                           every mesh level (default: coarse medium fine; each
#                                           mesh type) builds and passes checkMesh; cartesian
#                                           meshes axis-aligned
#   foam_test.sh run   FOAMCASES CASE T     coarse run to T s: 'End', continuity, water balance;
#                                           body-fitted when the rebuilt solvers are there
#   foam_test.sh canary FOAMCASES SOLVERS   the reconstruct canary passes with the rebuilt
#                                           potentialFoam (SOLVERS/bin) and fails with the
#                                           stock one; skipped (77) when the rebuilt solvers
#                                           could not be built (SOLVERS/status says why)
# Exit 77 (ctest: skipped) when OpenFOAM is not installed.
set -u
what=$1; foam=$(cd "$2" && pwd); shift 2
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
# shellcheck source-path=SCRIPTDIR source=../../scripts/lib/python.sh
source "$(dirname "${BASH_SOURCE[0]}")/../../scripts/lib/python.sh"  # py: the interpreter

needFoam() {
    if ! command -v blockMesh > /dev/null || [ ! -f "$WM_PROJECT_DIR/etc/controlDict" ]; then
        echo "OpenFOAM (blockMesh, $WM_PROJECT_DIR) not found: skipped"; exit 77
    fi
}
copyCase() {   # copyCase CASE -> prints the copy's folder
    local tmp
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/foamtest.XXXXXX")
    cp -rL "$foam/tools" "$foam/$1" "$tmp/"
    (cd "$tmp/$1" && ./Allclean)
    echo "$tmp"
}

case $what in
dicts)
    wcmps=$1
    "$foam/tools/blockMeshDicts.sh" "$wcmps" check || exit 1
    # the lean scenes (issue 19) beside the generator's own list
    for d in "$foam"/*_lean; do
        [ -f "$d/Allrun" ] && { "$foam/tools/blockMeshDicts.sh" "$wcmps" check "$(basename "$d")" || exit 1; }
    done
    "$py" "$(dirname "$0")/check_case_parameters.py" "$foam" "$foam/../mpsCases"
    ;;
mesh)
    needFoam
    c=$1; levels=${2:-coarse medium fine}
    tmp=$(copyCase "$c"); trap 'rm -rf "$tmp"' EXIT
    cd "$tmp/$c" || exit 1
    types="cartesian bodyFitted"
    grep -q '^caseCurvedBed=no' Allrun && types=cartesian
    status=0
    for level in $levels; do
        for type in $types; do
            ./Allclean
            if ! ./Allrun -mesh $level -meshType $type -meshOnly > log.Allrun 2>&1; then
                echo "FAIL $c $level $type:"; cat log.Allrun; status=1; continue
            fi
            cells=$(awk '/^ +cells:/ {print $2; exit}' log.checkMesh)
            nonorth=$(awk '/Mesh non-orthogonality Max:/ {print $4; exit}' log.checkMesh)
            patches=$(awk '/^Checking patch topology/ {p=1; next} p && NF==0 {exit} p && $1 != "Patch" {printf "%s ", $1}' log.checkMesh)
            echo "ok   $c $level $type: $cells cells, max non-orthogonality $nonorth deg, patches: $patches"
            for p in bed atmosphere frontAndBack; do
                echo " $patches " | grep -q " $p " || { echo "FAIL: no patch $p"; status=1; }
            done
            if [ "$type" = cartesian ] && ! awk -v n="$nonorth" 'BEGIN {exit !(n + 0 < 1e-6)}'; then
                echo "FAIL: the $type mesh is not axis-aligned (non-orthogonality $nonorth)"; status=1
            fi
        done
    done
    exit $status
    ;;
run)
    needFoam
    c=$1; T=$2
    tmp=$(copyCase "$c"); trap 'rm -rf "$tmp"' EXIT
    cd "$tmp/$c" || exit 1
    t0=$SECONDS
    if ! ./Allrun -mesh coarse -endTime "$T" > log.Allrun 2>&1; then
        echo "FAIL: Allrun"; cat log.Allrun; exit 1
    fi
    cat log.Allrun
    echo "Allrun took $((SECONDS - t0)) s"
    # With the rebuilt solvers built, a curved-bed case must have run body-fitted.
    if [ -n "${WCMPS_BUILD_DIR:-}" ] && grep -qs '^built' "$WCMPS_BUILD_DIR/openfoam/status" \
        && ! grep -q '^caseCurvedBed=no' Allrun && ! grep -q '^meshType bodyFitted' log.solver; then
        echo "FAIL: the rebuilt solvers are built but the case did not run body-fitted:"
        cat log.solver; exit 1
    fi
    tail -n 3 log.interFoam | grep -q '^End' || { echo "FAIL: interFoam did not end"; exit 1; }
    # Water balance: volume change vs the integrated boundary fluxes, to 1e-5 of the water
    # volume (measured: ~1e-7); continuity 'sum local' below 1e-2 (a blow-up gives > 1).
    "$py" "$foam/tools/foamSummary.py" . --check-balance 1e-5 --check-continuity 1e-2 \
        > log.check 2>&1; rc=$?
    grep -E "check|CHECK" log.check
    exit $rc
    ;;
canary)
    needFoam
    solvers=$1
    status=$(cat "$solvers/status" 2>/dev/null || echo "no $solvers/status (target openfoam_solvers not built)")
    echo "rebuilt solvers: $status"
    case $status in
        built*) ;;
        unavailable*) echo "SKIPPED: the fixed solvers are not built ($status); Allrun falls back to"
                      echo "         the stock interFoam and the cartesian (staircase) meshes"; exit 77 ;;
        *) echo "FAIL: the fixed solvers did not build"; exit 1 ;;
    esac
    rc=0
    "$foam/tools/reconstructCanary.sh" "$solvers/bin/potentialFoam"; crc=$?
    [ $crc -eq 0 ] || { echo "FAIL: the canary fails with the rebuilt potentialFoam (exit $crc)"; rc=1; }
    stock=$(command -v potentialFoam)
    if [ -n "$stock" ]; then
        "$foam/tools/reconstructCanary.sh" "$stock"; src=$?
        case $src in
            1) echo "ok: the canary detects the stock binary's wrong fvc::reconstruct" ;;
            0) echo "FAIL: the stock $stock passes the canary: either Debian fixed it (then the"
               echo "      rebuild is no longer needed) or the canary no longer detects the bug"; rc=1 ;;
            *) echo "FAIL: the canary could not run the stock $stock (exit $src)"; rc=1 ;;
        esac
    fi
    exit $rc
    ;;
*)
    echo "foam_test.sh: unknown test '$what'" >&2; exit 2 ;;
esac
