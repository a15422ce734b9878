# Which Python the project runs, for CMake: Debian's /usr/bin/python3, to which scripts/deps
# gives numpy, matplotlib and vtk (the python3 first on PATH may lack them). The same rule
# as scripts/lib/python.sh (the shell scripts) and study/common.py's PYTHON (the study).
#   WCMPS_PYTHON_PATH  where it is: what a tool names when it is not found
#   WCMPS_PYTHON       that interpreter when it is there (cached; -DWCMPS_PYTHON=... picks
#                      another), else WCMPS_PYTHON-NOTFOUND
# Included by compare/ (also when it is built on its own) and tests/study/.
include_guard(GLOBAL)
set(WCMPS_PYTHON_PATH /usr/bin/python3)
get_filename_component(_wcmps_python_dir "${WCMPS_PYTHON_PATH}" DIRECTORY)
get_filename_component(_wcmps_python_name "${WCMPS_PYTHON_PATH}" NAME)
find_program(WCMPS_PYTHON NAMES ${_wcmps_python_name} PATHS ${_wcmps_python_dir} NO_DEFAULT_PATH
  DOC "The project's Python (Debian's: numpy, matplotlib, vtk)")
unset(_wcmps_python_dir)
unset(_wcmps_python_name)
