#!/bin/bash
# Does this OpenFOAM compute fvc::reconstruct correctly on cells that are not aligned with
# the axes? interFoam takes its cell velocity from fvc::reconstruct, so a wrong one makes
# every body-fitted (curved-bed) mesh blow up within a few time steps.
#
# Test: uniform flow U = (1 0 0) through a straight 2D channel whose interior cells are
# sheared (two blocks meeting along a slanted edge). potentialFoam solves for the flux and
# sets U = fvc::reconstruct(phi), which must return (1 0 0) everywhere.
#
#   reconstructCanary.sh        exit 0: correct; exit 1: wrong (prints the error); 2: could not run
# Debian 12's OpenFOAM v1912 (1912.200626-1+b1) gives |U - (1 0 0)| by about 28 m/s here (interFoam: ruinous).
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
command -v potentialFoam > /dev/null || { echo "reconstructCanary: no potentialFoam" >&2; exit 2; }
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
mkdir -p "$d/system" "$d/0" "$d/constant"
H='FoamFile { version 2.0; format ascii; class dictionary; object'
cat > "$d/system/blockMeshDict" <<BM
$H blockMeshDict; }
scale 1;
vertices ( (0 0 0) (1 0 0) (1.4 1 0) (0 1 0) (2 0 0) (2 1 0)
           (0 0 0.1) (1 0 0.1) (1.4 1 0.1) (0 1 0.1) (2 0 0.1) (2 1 0.1) );
blocks ( hex (0 1 2 3 6 7 8 9) (10 10 1) simpleGrading (1 1 1)
         hex (1 4 5 2 7 10 11 8) (10 10 1) simpleGrading (1 1 1) );
edges ();
boundary (
  inlet { type patch; faces ((0 6 9 3)); }
  outlet { type patch; faces ((4 5 11 10)); }
  walls { type wall; faces ((0 1 7 6) (1 4 10 7) (3 9 8 2) (2 8 11 5)); }
  frontAndBack { type empty; faces ((0 3 2 1) (6 7 8 9) (1 2 5 4) (7 10 11 8)); }
);
BM
cat > "$d/system/controlDict" <<CD
$H controlDict; }
application potentialFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 1;
deltaT 1; writeControl timeStep; writeInterval 1; writeFormat ascii; writePrecision 10;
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
boundaryField { inlet { type fixedValue; value uniform (1 0 0); } outlet { type zeroGradient; }
  walls { type slip; } frontAndBack { type empty; } }
U0
cat > "$d/0/p" <<P0
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; }
  walls { type zeroGradient; } frontAndBack { type empty; } }
P0
(cd "$d" && blockMesh > log.blockMesh 2>&1 && potentialFoam > log.potentialFoam 2>&1) || {
    echo "reconstructCanary: blockMesh/potentialFoam failed:" >&2; tail -5 "$d"/log.* >&2; exit 2; }
err=$(awk '
    /^internalField/ { inside = 1; next }
    inside && /^\)/ { exit }
    inside && /^\(.*\)$/ { gsub(/[()]/, ""); e = ($1 - 1)^2 + $2^2; if (e > m) m = e }
    END { printf "%.3g", sqrt(m) }' "$d/0/U")
if awk -v e="$err" 'BEGIN { exit !(e < 1e-3) }'; then
    echo "reconstructCanary: ok (max |U - (1 0 0)| = $err m/s on sheared cells)"
    exit 0
fi
echo "reconstructCanary: WRONG: fvc::reconstruct of a uniform flow on sheared cells is off by $err m/s"
exit 1
