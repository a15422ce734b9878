#!/bin/bash
# Rebuilds OpenFOAM v1912's interFoam and potentialFoam from Debian's own source package
# (openfoam 1912.200626-1, fetched once by scripts/deps into the cache below) against the
# installed Debian libraries in /usr/lib, with -fno-tree-vectorize added to Debian's flags.
#
# Why (foamCases/README.md, "fvc::reconstruct"): fvcReconstruct.C's
# inv(surfaceSum(SfHat*Sf)) & surfaceSum(SfHat*ssf) reuses the vector tmp for its result,
# so Foam::dot writes the array it reads, through UList's `T* __restrict__ v_`; at wmake's
# -O3 GCC 12 vectorises that loop and reads back overwritten components. The templates are
# instantiated in each solver binary, so rebuilding the solvers (not the libraries) fixes it.
#
#   build-solvers.sh OUTDIR [fixed|debian]
#     fixed (default): Debian's flags + -fno-tree-vectorize; debian: Debian's flags as they are
#     (reproduces the stock binaries' bug). Binaries go to OUTDIR/bin, the work tree to
#     OUTDIR/tree, OUTDIR/status says "built ..." or "unavailable: <why>".
#   exit 0 built, or the source is not there (status "unavailable", loud message);
#   exit 1 the build itself failed.
# Environment: WCMPS_OPENFOAM_SRC_CACHE (default /var/cache/wcmps/openfoam-src);
# WCMPS_OPENFOAM_APPS (default "multiphase/interFoam basic/potentialFoam").
set -uo pipefail
out=${1:?usage: build-solvers.sh OUTDIR [fixed|debian]}
variant=${2:-fixed}
cache=${WCMPS_OPENFOAM_SRC_CACHE:-/var/cache/wcmps/openfoam-src}
version=1912.200626
debrev=1
mkdir -p "$out"
out=$(cd "$out" && pwd)
start=$(date +%s)
# The fixed variant is the one the foamCases use; its status is OUTDIR/status.
statusf=$out/status
[ "$variant" = fixed ] || statusf=$out/status.$variant

unavailable() {
    echo "unavailable: $*" > "$statusf"
    [ "$variant" = fixed ] && rm -rf "$out/bin" "$out/stamp"
    {
        echo "========================================================================"
        echo "build-solvers: NOT building the fixed interFoam/potentialFoam: $*"
        echo "  foamCases fall back to Debian's stock /usr/bin/interFoam (wrong"
        echo "  fvc::reconstruct on sheared cells: staircase meshes only), and the test"
        echo "  foam_canary is skipped. Fix: scripts/deps (needs Debian's archive)."
        echo "========================================================================"
    } >&2
    exit 0
}

dsc=$cache/openfoam_${version}-${debrev}.dsc
orig=$cache/openfoam_${version}.orig.tar.bz2
debtar=$cache/openfoam_${version}-${debrev}.debian.tar.xz
for f in "$dsc" "$orig" "$debtar"; do
    [ -f "$f" ] || unavailable "no $f (the source package was not fetched)"
done
command -v dpkg-buildflags > /dev/null || unavailable "no dpkg-buildflags (package dpkg-dev)"
[ -f /usr/lib/libfiniteVolume.so ] || unavailable "Debian's OpenFOAM libraries are not installed (package openfoam)"

# The sha256 of each file as the (signed) .dsc lists it.
for f in "$orig" "$debtar"; do
    want=$(awk -v n="$(basename "$f")" '/^Checksums-Sha256:/ {s = 1; next} /^[^ ]/ {s = 0}
                                          s && $3 == n {print $1}' "$dsc")
    have=$(sha256sum "$f" | cut -d' ' -f1)
    [ -n "$want" ] && [ "$want" = "$have" ] || unavailable "$(basename "$f"): sha256 differs from the .dsc"
done

fail() { echo "build-solvers: FAILED: $*" >&2; echo "failed: $*" > "$statusf"; [ "$variant" = fixed ] && rm -f "$out/stamp"; exit 1; }

tree=$out/tree
top=openfoam-OpenFOAM-v$version
# Only what interFoam and potentialFoam need: wmake, src, etc and the two solvers' folders.
if [ ! -f "$tree/.extracted" ]; then
    rm -rf "$tree"; mkdir -p "$tree"
    echo "build-solvers: extracting $(basename "$orig") (wmake, src, etc, two solvers)" >&2
    tar -xjf "$orig" -C "$tree" --strip-components=1 \
        "$top/wmake" "$top/src" "$top/etc" \
        "$top/applications/solvers/multiphase/interFoam" \
        "$top/applications/solvers/multiphase/VoF" \
        "$top/applications/solvers/basic/potentialFoam" || fail "tar $orig"
    tar -xJf "$debtar" -C "$tree" debian/patches || fail "tar $debtar"
    while read -r p; do
        case $p in ''|'#'*) continue ;; esac
        patch -s -p1 -d "$tree" < "$tree/debian/patches/$p" || fail "patch $p"
    done < "$tree/debian/patches/series"
    touch "$tree/.extracted"
fi

export WM_PROJECT=OpenFOAM WM_PROJECT_VERSION=v1912 WM_PROJECT_DIR=$tree
export WM_DIR=$tree/wmake WM_ARCH=linux64 WM_ARCH_OPTION=64 WM_COMPILER=Gcc
export WM_COMPILER_TYPE=system WM_COMPILE_OPTION=Opt WM_PRECISION_OPTION=DP
export WM_LABEL_SIZE=32 WM_LABEL_OPTION=Int32 WM_OSTYPE=POSIX WM_MPLIB=SYSTEMOPENMPI
export WM_OPTIONS=linux64GccDPInt32Opt WM_CC=gcc WM_CXX=g++ WM_NCOMPPROCS=${WM_NCOMPPROCS:-2}
export FOAM_SRC=$tree/src LIB_SRC=$tree/src FOAM_MPI=openmpi-system
export FOAM_LIBBIN=$tree/platforms/$WM_OPTIONS/lib FOAM_APPBIN=$out/bin.$variant
export FOAM_USER_LIBBIN=$FOAM_LIBBIN FOAM_USER_APPBIN=$FOAM_APPBIN FOAM_SITE_LIBBIN=$FOAM_LIBBIN
export PATH=$WM_DIR:$PATH
unset FOAM_EXTRA_CXXFLAGS
case $variant in fixed|debian) ;; *) fail "variant must be fixed or debian, not $variant" ;; esac
# Each variant its own object folder (build/$WM_OPTIONS) and platform folder.
[ "$variant" = fixed ] || export WM_OPTIONS=${WM_OPTIONS}DebianFlags FOAM_LIBBIN=$tree/platforms/${WM_OPTIONS}DebianFlags/lib
export FOAM_USER_LIBBIN=$FOAM_LIBBIN FOAM_SITE_LIBBIN=$FOAM_LIBBIN
# -g0: no debug information (Debian strips its binaries; the code is the same, the compile faster).
[ "$variant" = fixed ] && export FOAM_EXTRA_CXXFLAGS="-fno-tree-vectorize -g0"
[ "$variant" = debian ] && export FOAM_EXTRA_CXXFLAGS="-g0"

# Debian's libraries, linked through the tree's platform folder.
mkdir -p "$FOAM_LIBBIN" "$FOAM_APPBIN"
for l in /usr/lib/lib*.so; do
    n=$(basename "$l")
    [ -e "$FOAM_LIBBIN/$n" ] || ln -s "$l" "$FOAM_LIBBIN/$n"
done

# wmake does not track flags: objects built with other flags (or another dpkg-buildflags)
# are removed first.
flags="$(dpkg-buildflags --get CXXFLAGS | sed "s/-ffile-prefix-map=[^ ]*//") ${FOAM_EXTRA_CXXFLAGS:-}"
if [ "$(cat "$tree/.flags.$variant" 2>/dev/null)" != "$flags" ]; then
    rm -rf "$tree/build/$WM_OPTIONS" "$FOAM_APPBIN"
    mkdir -p "$FOAM_APPBIN"
    echo "$flags" > "$tree/.flags.$variant"
fi

log=$out/log.build.$variant
: > "$log"
(cd "$WM_DIR/src" && ./Allmake) >> "$log" 2>&1 || fail "wmake/src Allmake ($log)"
for d in OpenFOAM OSspecific/POSIX finiteVolume meshTools sampling dynamicFvMesh \
         transportModels/incompressible transportModels/interfaceProperties \
         transportModels/twoPhaseMixture transportModels/immiscibleIncompressibleTwoPhaseMixture \
         TurbulenceModels/turbulenceModels TurbulenceModels/incompressible; do
    [ -d "$FOAM_SRC/$d/lnInclude" ] || wmakeLnInclude "$FOAM_SRC/$d" >> "$log" 2>&1 \
        || fail "wmakeLnInclude $d ($log)"
done
apps=${WCMPS_OPENFOAM_APPS:-multiphase/interFoam basic/potentialFoam}
for app in $apps; do
    echo "build-solvers: wmake $app ($variant)" >&2
    (cd "$tree/applications/solvers/$app" && wmake) >> "$log" 2>&1 || {
        tail -20 "$log" >&2; fail "wmake $app ($log)"; }
done
for app in $apps; do e=${app##*/}; [ -x "$FOAM_APPBIN/$e" ] || fail "no $FOAM_APPBIN/$e"; done
if [ "$variant" = fixed ]; then
    rm -rf "$out/bin"; ln -s "bin.$variant" "$out/bin"
    echo "built $(date -u +%FT%TZ) openfoam $version-$debrev, Debian's flags + $FOAM_EXTRA_CXXFLAGS, $(( $(date +%s) - start )) s" > "$out/status"
    cat "$out/status" >&2
    touch "$out/stamp"
fi
exit 0
