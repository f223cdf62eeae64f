#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Every numeric option of every command refuses NaN (and each kind of range check the infinities)
by name, before any work.

The options are read from each command's --help (CLI11 marks their types FLOAT, INT, UINT), so an
option added later is covered without being listed here. Then the range rules of some options
(signs, zero, counts), which must be refused the same way.

usage: cli_options.py JOINTCAL WORKDIR
"""
import concurrent.futures
import re
import subprocess
import sys

jointcal, workdir = sys.argv[1], sys.argv[2]
commands = ["demo", "forward verify", "forward indentation", "forward humerus", "fit-permeability", "fit-growth", "compare",
            "sensitivity", "morphometrics", "stats", "tradeoff indentation", "tradeoff humerus", "report"]
failures = []


def refused(args, first_line):
    """The command exits with status 2, before any work, and its first line is `first_line`."""
    try:
        p = subprocess.run([jointcal] + args, cwd=workdir, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        failures.append(f"{' '.join(args)}: not refused (still running after 60 s)")
        return
    out = (p.stdout + p.stderr).strip()
    first = out.splitlines()[0] if out else ""
    if p.returncode != 2 or first != first_line:
        failures.append(f"{' '.join(args)}: status {p.returncode}, first line {first!r}; "
                        f"expected status 2 and {first_line!r}")


# "  --kb FLOAT:>=0   ..." or "  --kb-range FLOAT:>0 x 2   ..."
numeric = re.compile(r"^\s+(?:-\w,)?(--[\w-]+) (FLOAT|INT|UINT)(?::(\S+))?(?: x (\d+))?")
rules = {">0": "a positive finite number", ">=0": "a non-negative finite number", "finite": "a finite number"}
# Every option gets NaN; the infinities go to the first option of each rule (and command kind),
# since one check object serves every option of a rule: each start of the program costs 0.5-1 s.
cases, infinities_tried = [], set()
for command in commands:
    p = subprocess.run([jointcal] + command.split() + ["--help"], capture_output=True, text=True)
    assert p.returncode == 0, f"{command} --help: status {p.returncode}"
    for line in p.stdout.splitlines():
        m = numeric.match(line)
        if not m:
            continue
        option, kind, tag, count = m.group(1), m.group(2), m.group(3), int(m.group(4) or 1)
        if kind == "FLOAT" and tag is None:
            failures.append(f"{command} {option}: a FLOAT option without a range check")
            continue
        rule_key = (kind, tag, command.split()[0])
        bads = ["nan"] if rule_key in infinities_tried else ["nan", "inf", "-inf"]
        infinities_tried.add(rule_key)
        for bad in bads:
            args = command.split() + [option, ",".join([bad] * count)]
            if tag is not None:
                rule = rules.get(tag, "a number in " + tag)
                cases.append((args, f"{option}: must be {rule}, not '{bad}'"))
            else:
                cases.append((args, f"Could not convert: {option} = {bad}"))

# Range rules: signs and zeros where they make no sense, and counts.
cases += [(args.split(), message) for args, message in [
    ("forward humerus --kb -1", "--kb: must be a non-negative finite number, not '-1'"),
    ("forward humerus --km -1e-5", "--km: must be a non-negative finite number, not '-1e-5'"),
    ("forward humerus --time-step 0", "--time-step: must be a positive finite number, not '0'"),
    ("fit-growth --reference-kb -1", "--reference-kb: must be a positive finite number, not '-1'"),
    ("fit-growth --kb-range 1e-7,-1", "--kb-range: must be a positive finite number, not '-1'"),
    ("fit-growth --max-time 0", "--max-time: must be a positive finite number, not '0'"),
    ("fit-growth --global-evaluations -3", "Could not convert: --global-evaluations = -3"),
    ("forward indentation --output x.csv --K0 0", "--K0: must be a positive finite number, not '0'"),
    ("forward indentation --output x.csv --lambda -1", "--lambda: must be a non-negative finite number, not '-1'"),
    ("morphometrics --trim 1.5", "--trim: must be a number in [0,0.9], not '1.5'"),
    ("sensitivity ishigami --method morris --samples 64", "jointcal: option --samples: applies to the sobol and oat "
                                                          "methods only, not morris"),
    ("sensitivity ishigami --bootstrap 0", "jointcal: option --bootstrap: the 95 % intervals need at least 100 "
                                           "resamples"),
    ("tradeoff humerus --epochs 0", "jointcal: option --epochs: at least one epoch"),
]]
with concurrent.futures.ThreadPoolExecutor(4) as pool:
    list(pool.map(lambda case: refused(*case), cases))

for f in failures:
    print("FAILED:", f)
print(f"{len(cases)} refusals checked, {len(failures)} failed")
sys.exit(1 if failures else 0)
