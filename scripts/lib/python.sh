# shellcheck shell=bash
# Which Python the project's shell scripts run (sourced; sets py): Debian's /usr/bin/python3,
# to which scripts/deps gives numpy, matplotlib and vtk (the python3 first on PATH may lack
# them), else the python3 on PATH. The same rule as study/common.py's PYTHON (the study
# package) and cmake/WcmpsPython.cmake (the comparison tool and the study tests).
# foamCases/tools/RunFunctions keeps its own copy of the rule: a case copied out with its
# tools folder has no scripts/ beside it.
# shellcheck disable=SC2034  # py is read by the scripts that source this
if [[ -x /usr/bin/python3 ]]; then py=/usr/bin/python3; else py=python3; fi
