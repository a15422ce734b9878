"""Shared set-up of the study tests: the executables from the environment (CMake sets
WCMPS_EXE and MPSVOF_COMPARE), a temporary results folder, tiny run settings."""
import os
import shutil
import tempfile
import unittest
from pathlib import Path

from study.common import ROOT, have_openfoam

WCMPS = os.environ.get("WCMPS_EXE", str(ROOT / "build" / "bin" / "wcmps"))
COMPARE = os.environ.get("MPSVOF_COMPARE", str(ROOT / "build" / "bin" / "mpsvof-compare"))
SCENE = "ogee45_H100"          # the smallest paired scene
# A few steps: coarse Δl = 0.01 m, Δt = 1.27e-4 s -> 0.004 s is 32 steps.
TINY_END = 0.004
TINY_MPS_SETS = {"time.output_interval": "0.001", "time.probe_interval": "0.0005"}
TINY_VOF_SETS = {"writeInterval": "0.002"}


def need_wcmps(test):
    if not Path(WCMPS).is_file():
        raise unittest.SkipTest(f"no wcmps at {WCMPS} (build it first)")


def need_compare(test):
    if not Path(COMPARE).is_file():
        raise unittest.SkipTest(f"no mpsvof-compare at {COMPARE}")


def need_foam(test):
    if not have_openfoam():
        raise unittest.SkipTest("OpenFOAM (interFoam) is not installed")
    if not (ROOT / "foamCases" / SCENE / "Allrun").is_file():
        raise unittest.SkipTest(f"no foamCases/{SCENE}")


class TempDir:
    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="study_test_"))

    def tearDown(self):
        if os.environ.get("STUDY_KEEP_TMP"):
            print(f"kept {self.tmp}")
        else:
            shutil.rmtree(self.tmp, ignore_errors=True)


def context():
    from study.runner import Context
    return Context(wcmps=WCMPS, compare=COMPARE, nice=[])
