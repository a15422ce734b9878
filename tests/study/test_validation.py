"""The page generator (study/validation.py, scripts/validation) on a temporary checkout: a
results folder with a battery table and its accuracy.json, a rating table without one, a
study's runs.csv, and a page whose blocks name them and a file that is absent. Replacement,
the stamp (date and solver from the JSON, the date alone without it), the section selector,
the status table, the absent-file rule and --check. No solver runs."""
import io
import json
import os
import subprocess
import sys
import unittest

from helpers import TempDir
from study import validation
from study.common import ROOT

BATTERY = """# Accuracy battery: variant `default_today`

Overrides: none.

## Ogees

| scene | C |
|---|---|
| ogee45_H100 | 2.03 |

## Curved beds

| scene | depth [m] |
|---|---|
| curvedBed_q1115 | 0.4557 |
"""

PAGE = """# A page

Hand-written set-up.

<!-- generated: results/accuracy/default_today/table.md -->
old battery
<!-- end generated -->

Between.

<!-- generated: results/accuracy/default_today/table.md#Curved beds -->
old beds
<!-- end generated -->

<!-- generated: results/rating/ogee45/default/rating.md -->
old rating
<!-- end generated -->

<!-- generated: results/accuracy/absent/table.md -->
| the committed table | stays |
<!-- end generated -->

Hand-written discussion.
"""

RUNS = ("scene,method,level,run,spacing_m,cpu_s,sim_time_s,status,hyd.discharge_coefficient,hyd.head_m,"
        "ref.nappe_elevation.rmse\n"
        "ogee45_H100,mps,medium,mps_medium,0.005,33.3,3.0,ok,2.04,0.05861,0.0125\n"
        "ogee45_H100,vof,medium,vof_medium,0.005,39.4,3.0,ok,2.22,0.05509,0.0074\n"
        "ogee45_H100,mps,coarse,mps_coarse,0.01,3.96,3.0,ok,2.03,0.05880,0.0139\n")


class Generator(TempDir, unittest.TestCase):
    def setUp(self):
        super().setUp()
        acc = self.tmp / "results" / "accuracy" / "default_today"
        acc.mkdir(parents=True)
        (acc / "table.md").write_text(BATTERY)
        (acc / "accuracy.json").write_text(json.dumps({"meta": {
            "date": "2026-12-21 22:41:40 UTC", "wcmps": "results/.bin/wcmps-e519d6a10ce51cd2"}}))
        rat = self.tmp / "results" / "rating" / "ogee45" / "default"
        rat.mkdir(parents=True)
        (rat / "rating.md").write_text("# Rating curve\n\n![C against H_e/H_d](rating.png)\n"
                                       "![a study's plot](ogee45/compare/plots/c.png)\n\n"
                                       "| H_e/H_d | C |\n|---|---|\n| 1 | 2.2 |\n")
        os.utime(rat / "rating.md", (1766361600, 1766361600))   # 2025-12-22 00:00 UTC
        (self.tmp / "docs").mkdir()
        self.page = self.tmp / "docs" / "page.md"
        self.page.write_text(PAGE)

    def run_it(self, check=False, names=("docs/page.md",)):
        warn, logged = validation.Warn(), []
        changed = validation.run(self.tmp, list(names), check=check, warn=warn, log=logged.append)
        return changed, warn.messages

    def test_blocks_are_replaced_and_stamped(self):
        changed, warnings = self.run_it()
        self.assertEqual(changed, [self.page])
        text = self.page.read_text()
        self.assertNotIn("old battery", text)
        self.assertNotIn("old beds", text)
        self.assertNotIn("old rating", text)
        # the whole table without its title, stamped with the JSON's date and solver
        self.assertIn("2026-12-21 22:41:40 UTC, solver `wcmps-e519d6a10ce51cd2`", text)
        self.assertNotIn("# Accuracy battery", text)
        self.assertIn("| ogee45_H100 | 2.03 |", text)
        # the section only
        beds = text.split("<!-- generated: results/accuracy/default_today/table.md#Curved beds -->")[1]
        beds = beds.split("<!-- end generated -->")[0]
        self.assertIn("| curvedBed_q1115 | 0.4557 |", beds)
        self.assertNotIn("ogee45_H100", beds)
        # without a JSON: the file's date and no solver
        self.assertIn("2025-12-22 00:00 UTC (the results name no solver)", text)
        # the rating's figure lies beside its results file, untracked: its link is left out
        self.assertIn("| 1 | 2.2 |", text)
        self.assertNotIn("rating.png", text)
        self.assertNotIn("c.png", text)
        # the hand-written text around the blocks is kept
        for kept in ("Hand-written set-up.", "Between.", "Hand-written discussion."):
            self.assertIn(kept, text)

    def test_the_claims_file_names_its_solver_and_no_machine_path(self):
        # scripts/claims' writer: the results folder as the user named it, the solver by its
        # name, and a JSON beside it that gives the page's copy its stamp
        from study import claims
        results = self.tmp / "results"
        meta = {"command": "scripts/claims --jobs 2", "results": "results", "sets": {}, "variant": "",
                "wcmps": str(results / ".bin" / "wcmps-0123456789abcdef"), "date": "2026-12-25 09:46 UTC"}
        claims.write_claims(results / "claims.md", [], [], [], meta)
        self.page.write_text("# Claims\n\n<!-- generated: results/claims.md -->\nold\n<!-- end generated -->\n")
        self.run_it()
        text = self.page.read_text()
        self.assertIn("from `results/claims.md`, 2026-12-25 09:46 UTC, solver `wcmps-0123456789abcdef`", text)
        self.assertIn("from the runs under `results` (solver `wcmps-0123456789abcdef`)", text)
        self.assertNotIn(str(self.tmp), text)

    def test_an_absent_file_leaves_its_block_and_warns(self):
        _, warnings = self.run_it()
        text = self.page.read_text()
        self.assertIn("<!-- generated: results/accuracy/absent/table.md -->\n"
                      "| the committed table | stays |\n<!-- end generated -->", text)
        self.assertEqual(len(warnings), 1)
        self.assertIn("results/accuracy/absent/table.md absent", warnings[0])

    def test_a_second_run_changes_nothing(self):
        self.run_it()
        once = self.page.read_text()
        changed, _ = self.run_it()
        self.assertEqual(changed, [])
        self.assertEqual(self.page.read_text(), once)

    def test_check_changes_nothing_and_says_so(self):
        changed, _ = self.run_it(check=True)
        self.assertEqual(changed, [self.page])
        self.assertEqual(self.page.read_text(), PAGE)
        self.run_it()
        changed, _ = self.run_it(check=True)
        self.assertEqual(changed, [])

    def test_status_table_from_the_studies(self):
        scene = self.tmp / "results" / "ogee45_H100"
        scene.mkdir(parents=True)
        (scene / "runs.csv").write_text(RUNS)
        self.page.write_text("<!-- generated: status:ogee45_H100 -->\nold\n<!-- end generated -->\n")
        self.run_it()
        text = self.page.read_text()
        # C against WES at the run's own H_e = η + U²/2g: q = 0.031, H_d = 0.05 (ogee45_H100.toml)
        self.assertIn("| ogee45_H100 | WC-MPS | 0.005 | C 2.04 (-9.5 % vs WES) | 12.5 | 33.3 | 11.1 |", text)
        self.assertIn("| ogee45_H100 | interFoam | 0.005 | C 2.22 (-0.9 % vs WES) | 7.4 | 39.4 | 13.1 |", text)
        self.assertNotIn("3.96", text)              # the coarse run is not the case's spacing
        # a scene without a study keeps the committed table
        self.page.write_text("<!-- generated: status:ogee45_H100,ogee60_H100 -->\nold\n<!-- end generated -->\n")
        _, warnings = self.run_it()
        self.assertIn("\nold\n", self.page.read_text())
        self.assertIn("ogee60_H100", warnings[0])

    def test_status_row_of_the_dam_break_gives_its_front_against_the_other_method(self):
        scene = self.tmp / "results" / "damBreak"
        scene.mkdir(parents=True)
        (scene / "runs.csv").write_text(
            "scene,method,level,run,spacing_m,cpu_s,sim_time_s,status,other.surge_position.bias,other.surge_position.rmse\n"
            "damBreak,mps,medium,mps_medium,0.02,48.3,0.9,ok,-0.0471,0.0689\n"
            "damBreak,vof,medium,vof_medium,0.02,65.4,0.9,ok,0.0471,0.0689\n")
        self.page.write_text("<!-- generated: status:damBreak -->\nold\n<!-- end generated -->\n")
        self.run_it()
        text = self.page.read_text()
        self.assertIn("| damBreak | WC-MPS | 0.02 | front -0.047 m vs interFoam (RMSE 0.069 m) |  | 48.3 | 53.7 |", text)
        self.assertIn("| damBreak | interFoam | 0.02 | front +0.047 m vs WC-MPS (RMSE 0.069 m) |  | 65.4 | 72.7 |", text)

    def test_the_script_exits_1_under_check_when_a_page_would_change(self):
        def script(*args):
            return subprocess.run([str(ROOT / "scripts" / "validation"), "--root", str(self.tmp), *args],
                                  capture_output=True, text=True)
        p = script("--check", "docs/page.md")
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn("would change", p.stdout)
        self.assertIn("absent", p.stderr)
        self.assertEqual(self.page.read_text(), PAGE)
        p = script("docs/page.md")
        self.assertEqual(p.returncode, 0, p.stderr)
        p = script("--check", "docs/page.md")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)


if __name__ == "__main__":
    unittest.main()
