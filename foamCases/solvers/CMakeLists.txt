# interFoam and potentialFoam rebuilt from Debian's own source package (openfoam
# 1912.200626-1, fetched by scripts/deps into /var/cache/wcmps/openfoam-src) against the
# installed Debian libraries, with -fno-tree-vectorize: Debian's binaries compute
# fvc::reconstruct wrongly on cells not aligned with the axes (foamCases/README.md).
# Outputs: <build>/openfoam/bin/{interFoam,potentialFoam} and <build>/openfoam/status
# ("built ..." or "unavailable: <why>": the build goes on without them, loudly, and the
# foamCases fall back to the stock binaries and staircase meshes).
set(WCMPS_OPENFOAM_SRC_CACHE "/var/cache/wcmps/openfoam-src" CACHE PATH
    "Folder holding Debian's openfoam source package (scripts/deps fetches it)")
set(_of_out ${CMAKE_BINARY_DIR}/openfoam)
set(_of_script ${CMAKE_CURRENT_SOURCE_DIR}/build-solvers.sh)
# The stamp is written only when the solvers were built; while the source package is
# missing, every build tries again (a few milliseconds) and says so.
add_custom_command(
  OUTPUT ${_of_out}/stamp
  COMMAND ${CMAKE_COMMAND} -E env WCMPS_OPENFOAM_SRC_CACHE=${WCMPS_OPENFOAM_SRC_CACHE}
          nice -n 10 bash ${_of_script} ${_of_out} fixed
  DEPENDS ${_of_script}
  BYPRODUCTS ${_of_out}/bin.fixed/interFoam ${_of_out}/bin.fixed/potentialFoam ${_of_out}/status
  COMMENT "Building interFoam and potentialFoam from Debian's openfoam source package (-fno-tree-vectorize)"
  VERBATIM USES_TERMINAL)
add_custom_target(openfoam_solvers ALL DEPENDS ${_of_out}/stamp)
