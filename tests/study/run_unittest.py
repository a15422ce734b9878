"""Runs one study test module the way `python -m unittest discover -p PATTERN` does, but
exits 77 (ctest's SKIP_RETURN_CODE here) when no test ran or every test skipped, so that
ctest reports "skipped" instead of a pass that tested nothing."""
import sys
import unittest
from pathlib import Path

SKIPPED = 77


def main(pattern):
    here = Path(__file__).resolve().parent
    suite = unittest.defaultTestLoader.discover(str(here), pattern=pattern, top_level_dir=str(here))
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    if not result.wasSuccessful():
        return 1
    if result.testsRun == 0 or len(result.skipped) == result.testsRun:
        print(f"{pattern}: {result.testsRun} tests, all skipped: reported as skipped", file=sys.stderr)
        return SKIPPED
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
