#!/bin/bash
# Does this potentialFoam (and so the interFoam built with it from the same source and
# flags) compute fvc::reconstruct correctly on cells that are not aligned with the axes?
# interFoam takes its cell velocity from fvc::reconstruct, so a wrong one makes every
# body-fitted (curved-bed) mesh blow up within a few time steps.
#
# Test: a straight 2D channel of 40 x 5 rectangular cells (0.05 x 0.2 m), rotated by 30
# degrees, so every face is inclined and the cells are anisotropic (sum SfHat*Sf has
# off-diagonal terms), but the mesh is orthogonal and uniform: the potential flow
# Phi = linear along the channel is the exact discrete solution, so potentialFoam's flux is
# the exact uniform flux U0 . Sf (to the solver tolerance 1e-12), and U = reconstruct(phi)
# must return U0 = (cos 30, sin 30, 0) to round-off. The old sheared-channel canary also
# measured potentialFoam's own flux error (0.048 m/s with a correct reconstruct).
#
#   reconstructCanary.sh [POTENTIALFOAM]   exit 0: correct (max error < 1e-8 m/s);
#                                          1: wrong (prints the error); 2: could not run
# Measured: Debian 12's stock potentialFoam (1912.200626-1+b1) 27 m/s; rebuilt from the
# source package with Debian's flags 27 m/s; with -fno-tree-vectorize (foamCases/solvers)
# 9.3e-14 m/s.
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
pf=${1:-potentialFoam}
command -v "$pf" > /dev/null || { echo "reconstructCanary: no potentialFoam ($pf)" >&2; exit 2; }
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
mkdir -p "$d/system" "$d/0" "$d/constant"
H='FoamFile { version 2.0; format ascii; class dictionary; object'
cat > "$d/system/blockMeshDict" <<BM
$H blockMeshDict; }
scale 1;
vertices ( (0 0 0) (1.7320508075688772 1 0) (1.2320508075688772 1.8660254037844386 0)
           (-0.5 0.8660254037844386 0)
           (0 0 0.1) (1.7320508075688772 1 0.1) (1.2320508075688772 1.8660254037844386 0.1)
           (-0.5 0.8660254037844386 0.1) );
blocks ( hex (0 1 2 3 4 5 6 7) (40 5 1) simpleGrading (1 1 1) );
edges ();
boundary (
  inlet { type patch; faces ((0 4 7 3)); }
  outlet { type patch; faces ((1 2 6 5)); }
  walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }
  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
BM
cat > "$d/system/controlDict" <<CD
$H controlDict; }
application potentialFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 1;
deltaT 1; writeControl timeStep; writeInterval 1; writeFormat ascii; writePrecision 17;
CD
cat > "$d/system/fvSchemes" <<FS
$H fvSchemes; }
ddtSchemes { default steadyState; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
FS
cat > "$d/system/fvSolution" <<SO
$H fvSolution; }
solvers { Phi { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; } p { \$Phi; } }
potentialFlow { nNonOrthogonalCorrectors 20; }
SO
cat > "$d/0/U" <<U0
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField { inlet { type fixedValue; value uniform (0.8660254037844386 0.5 0); } outlet { type zeroGradient; }
  walls { type slip; } frontAndBack { type empty; } }
U0
cat > "$d/0/p" <<P0
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; }
  walls { type zeroGradient; } frontAndBack { type empty; } }
P0
(cd "$d" && blockMesh > log.blockMesh 2>&1 && "$pf" > log.potentialFoam 2>&1) || {
    echo "reconstructCanary: blockMesh/potentialFoam failed:" >&2; tail -5 "$d"/log.* >&2; exit 2; }
err=$(awk '
    /^internalField/ { inside = 1; next }
    inside && /^\)/ { exit }
    inside && /^\(.*\)$/ { gsub(/[()]/, ""); e = ($1 - 0.8660254037844386)^2 + ($2 - 0.5)^2; if (e > m) m = e }
    END { printf "%.3g", sqrt(m) }' "$d/0/U")
[ -n "$err" ] || { echo "reconstructCanary: no U written by $pf" >&2; exit 2; }
if awk -v e="$err" 'BEGIN { exit !(e < 1e-8) }'; then
    echo "reconstructCanary: ok (max |U - U0| = $err m/s, exact uniform flux on inclined cells; $pf)"
    exit 0
fi
echo "reconstructCanary: WRONG (max |U - U0| = $err m/s, exact uniform flux on inclined cells; $pf)"
exit 1
