"""foamCases/tools/foamSummary.py on a case folder made here (no OpenFOAM needed): the call
forms of Allrun ('foamSummary.py .') and of foam_test.sh ('. --check-balance TOL
--check-continuity TOL'), --json and --window, and its exit codes (0; 1 a check failed;
2 bad arguments; no arguments: the help, 0). The numbers are the case's by construction:
constant boundary fluxes, a water volume that follows them up to a known error, level lines
whose alpha steps at a known height."""
import json
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

TOOL = Path(__file__).resolve().parents[2] / "foamCases" / "tools" / "foamSummary.py"
THICKNESS, Q = 0.01, 0.031              # [m], [m²/s]
DT, STEPS, V0 = 0.01, 50, 0.05
F_IN = -Q * THICKNESS                   # outward flux [m³/s]
F_OUT = 0.9 * Q * THICKNESS
LEAK = 1e-6                             # [m³/s] the volume gains beyond the boundary fluxes
SURFACE = {"upstream": 0.05, "crest": 0.03}


def table(path, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("# Time value\n" + "".join(f"{t:g} {v:.12g}\n" for t, v in rows))


def make_case(root, name="ogee45_H100"):
    c = Path(root) / name
    (c / "0" / "include").mkdir(parents=True)
    (c / "0" / "include" / "inflow").write_text(f"thickness {THICKNESS};\ndischarge {Q};\n")
    (c / "log.solver").write_text("interFoam /x/interFoam\ncanary ok\nmeshType bodyFitted\n")
    (c / "log.checkMesh").write_text("    cells:           1234\n")
    times = [round(DT * k, 6) for k in range(STEPS + 1)]
    log = ["nProcs : 2\n"]
    for t in times[1:]:
        log.append(f"Time = {t:g}\n\ntime step continuity errors : sum local = {1e-6 * t:g}, global = 1e-20\n"
                   f"ExecutionTime = {10 * t:.2f} s  ClockTime = {int(11 * t)} s\n\n")
    (c / "log.interFoam").write_text("".join(log) + "End\n")
    pp = c / "postProcessing"
    table(pp / "waterVolume" / "0" / "volFieldValue.dat",
          [(t, V0 - (F_IN + F_OUT) * t + LEAK * t) for t in times])
    table(pp / "inletFlux" / "0" / "surfaceFieldValue.dat", [(t, F_IN) for t in times])
    table(pp / "outletFlux" / "0" / "surfaceFieldValue.dat", [(t, F_OUT) for t in times])
    for t in (0.1, 0.2, 0.3, 0.4, 0.5):
        d = pp / "lines" / f"{t:g}"
        d.mkdir(parents=True)
        for station, top in SURFACE.items():
            # alpha 1 on the points 0.01 m apart from y = -0.1 below top - 1 mm, 0 above: the
            # integral puts the level half way between the last wet and the first dry point
            ys = [-0.1 + 0.01 * k for k in range(21)]
            (d / f"{station}_alpha.water_p.xy").write_text(
                "".join(f"-0.2 {y:g} 0 {1.0 if y < top - 0.001 else 0.0} 0\n" for y in ys))
    return c


class FoamSummary(unittest.TestCase):
    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="foam_summary_"))
        self.case = make_case(self.tmp)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def run_tool(self, *args, cwd=None):
        return subprocess.run([sys.executable, str(TOOL), *args], cwd=cwd or self.case,
                              capture_output=True, text=True, timeout=60)

    def test_allrun_call(self):
        r = self.run_tool(".")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        s = json.loads((self.case / "postProcessing" / "summary.json").read_text())
        self.assertEqual((s["case"], s["cells"], s["time_steps"], s["ranks"], s["ended"]),
                         ("ogee45_H100", 1234, STEPS, 2, True))
        self.assertAlmostEqual(s["water_balance"]["error_m3"], LEAK * DT * STEPS, delta=1e-12)
        self.assertAlmostEqual(s["discharge_in_m2s"], Q, places=9)
        self.assertAlmostEqual(s["discharge_out_m2s"], 0.9 * Q, places=9)
        self.assertEqual(s["window_s"], [0.75 * DT * STEPS, DT * STEPS])
        # the alpha step between the points at 0.04 and 0.05 m: level 0.045 m (trapezoids)
        self.assertAlmostEqual(s["levels"]["upstream"]["surface_mean_m"], 0.045, places=9)
        self.assertAlmostEqual(s["levels"]["upstream"]["depth_mean_m"], 0.045 + 0.075, places=9)
        self.assertIn("summary of ogee45_H100", r.stdout)

    def test_foam_test_call(self):
        rel = LEAK * DT * STEPS / V0
        r = self.run_tool(".", "--check-balance", f"{2 * rel:g}", "--check-continuity", "1e-2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("check: water balance error", r.stdout)
        self.assertIn("check: continuity 'sum local'", r.stdout)
        r = self.run_tool(".", "--check-balance", f"{rel / 2:g}", "--check-continuity", "1e-2")
        self.assertEqual(r.returncode, 1)
        self.assertIn("CHECK FAILED: water balance error", r.stdout)
        r = self.run_tool(".", "--check-continuity", "1e-9")
        self.assertEqual(r.returncode, 1)
        self.assertIn("CHECK FAILED: continuity", r.stdout)

    def test_json_and_window(self):
        out = self.tmp / "elsewhere" / "s.json"
        r = self.run_tool(str(self.case), "--json", str(out), "--window", "0.2", "0.4", cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(json.loads(out.read_text())["window_s"], [0.2, 0.4])
        self.assertFalse((self.case / "postProcessing" / "summary.json").exists())

    def test_bad_arguments_and_help(self):
        r = self.run_tool(".", "--bogus")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--bogus", r.stderr)
        r = self.run_tool(".", "--window", "0.2")
        self.assertEqual(r.returncode, 2)
        for args in ((), ("--help",)):
            r = self.run_tool(*args)
            self.assertEqual(r.returncode, 0)
            self.assertIn("usage: foamSummary.py", r.stdout)
            self.assertIn("--check-balance TOL", r.stdout)


if __name__ == "__main__":
    unittest.main()
