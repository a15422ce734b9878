#!/usr/bin/env python3
"""The flow parameters of each foamCases case equal those of its mpsCases scene file:
q (Allrun caseDischarge = [inlet] discharge), the initial water (setFieldsDict box top =
[[fluid]] max y; damBreak: max x as well), endTime and writeInterval (controlDict =
[time] end_time, output_interval).

    check_case_parameters.py FOAMCASES MPSCASES
"""
import os
import re
import sys
import tomllib


def num(text, pattern, what, path):
    m = re.search(pattern, text, re.M)
    if not m:
        raise SystemExit("%s: no %s" % (path, what))
    return float(m.group(1))


def main():
    foam, mps = sys.argv[1:3]
    bad = 0
    cases = sorted(d for d in os.listdir(foam) if os.path.isfile(os.path.join(foam, d, "Allrun")))
    for c in cases:
        toml = os.path.join(mps, c + ".toml")
        if not os.path.exists(toml):
            print("FAIL %s: no %s" % (c, toml)); bad += 1; continue
        t = tomllib.load(open(toml, "rb"))
        allrun = open(os.path.join(foam, c, "Allrun")).read()
        sf = open(os.path.join(foam, c, "system", "setFieldsDict")).read()
        cd = open(os.path.join(foam, c, "system", "controlDict")).read()
        q = num(allrun, r"^caseDischarge=([-\d.eE+]+)", "caseDischarge", c + "/Allrun")
        box = re.search(r"box\s+\(([^()]*)\)\s*\(([^()]*)\)", sf)
        top = [float(v) for v in box.group(2).split()]
        want = {
            "q": (q, t.get("inlet", {}).get("discharge", 0.0)),
            "level": (top[1], t["fluid"][0]["max"][1]),
            "endTime": (num(cd, r"^endTime\s+([-\d.eE+]+);", "endTime", c), t["time"]["end_time"]),
            "writeInterval": (num(cd, r"^writeInterval\s+([-\d.eE+]+);", "writeInterval", c),
                              t["time"]["output_interval"]),
        }
        if "inlet" not in t:
            want["column width"] = (top[0], t["fluid"][0]["max"][0])
        for k, (a, b) in want.items():
            if abs(a - b) > 1e-9 * max(1.0, abs(b)):
                print("FAIL %s: %s is %g in foamCases, %g in %s" % (c, k, a, b, toml)); bad += 1
        print("%s %s: %s" % ("ok  " if not bad else "    ", c,
                             ", ".join("%s %g" % (k, v[0]) for k, v in want.items())))
    if not cases:
        print("FAIL: no cases under %s" % foam); bad = 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
