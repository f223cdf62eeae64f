#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Fits killed with SIGKILL resume to the bit-identical estimate, repeating no finished evaluation.

For `fit-growth` (idealised humerus, short cycles) and an FE `fit-permeability` (a short gel curve,
a coarse mesh): an uninterrupted reference run, then one run killed at each of several points and
resumed (--resume) after each kill:
  - during the first cycle or FE solve (the journal holds no record yet),
  - between evaluations (the journal holds some records),
  - while writing the journal (a torn last line, as a kill inside write() leaves it),
  - while writing the HDF5 result (its temporary exists): the result file must then be absent.
At the end the summary's estimates and chi2 equal the reference's exactly, and the journal holds
every record once.

usage: cli_kill_resume.py JOINTCAL WORKDIR SOURCE_DIR
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

jointcal, workdir, source = sys.argv[1], sys.argv[2], sys.argv[3]
work = os.path.join(workdir, "kill-resume")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def records(journal):
    """The complete records of a journal (its header left out)."""
    if not os.path.exists(journal):
        return []
    with open(journal) as f:
        lines = f.read().split("\n")[:-1]  # a line without its newline is torn
    return [json.loads(line) for line in lines[1:]]


def run(args, statuses=(0, 1)):
    """Runs the command; 1 (a fit stopped by its iteration limit) still writes every file."""
    p = subprocess.run([jointcal] + args, cwd=work, capture_output=True, text=True, timeout=600)
    if p.returncode not in statuses:
        sys.exit(f"{' '.join(args)}: status {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def kill_when(args, ready, what):
    """Starts the command, kills it with SIGKILL as soon as ready(seconds since the start) holds;
    False if it finished first."""
    began = time.monotonic()
    p = subprocess.Popen([jointcal] + args, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while p.poll() is None:
        if ready(time.monotonic() - began):
            p.send_signal(signal.SIGKILL)
            p.wait()
            print(f"  killed {what}")
            return True
        time.sleep(0.0005)
    print(f"  finished before it could be killed {what}")
    return False


def kill_and_resume(name, args, key, output, summary):
    """The reference run, then the killed-and-resumed one; compares them."""
    journal = output + ".journal"
    run(args + ["--output", "ref-" + output, "--summary", "ref-" + summary])
    reference = json.load(open(os.path.join(work, "ref-" + summary)))
    full = len(records(os.path.join(work, "ref-" + output + ".journal")))
    path = lambda f: os.path.join(work, f)
    cut = args + ["--output", output, "--summary", summary]

    print(f"{name}: {full} journaled records uninterrupted")
    killed = kill_when(cut, lambda t: t > 0.5 and os.path.exists(path(journal)) and not records(path(journal)),
                       "during the first solve")
    assert killed, "the first solve ended before the kill"
    start_records = len(records(path(journal)))
    kill_when(cut + ["--resume"], lambda t: len(records(path(journal))) >= start_records + max(2, full // 3),
              "between evaluations")
    # A kill inside write() leaves a torn last line.
    with open(path(journal), "a") as f:
        f.write('{"torn": [1, 2')
    kill_when(cut + ["--resume"], lambda t: len(records(path(journal))) >= min(full, start_records + 2 * full // 3),
              "after a torn journal line")
    hit = kill_when(cut + ["--resume"], lambda t: os.path.exists(path(output + ".partial")), "while writing the result")
    if hit:
        assert not os.path.exists(path(output)), f"{output} exists after a kill while it was written"
    run(cut + ["--resume"])

    resumed = json.load(open(path(summary)))
    for k in key:
        assert resumed[k] == reference[k], f"{name}: {k} {resumed[k]} against {reference[k]}"
    done = records(path(journal))
    keys = [json.dumps(r.get("x", r.get("log10_K0_mu_lambda", r.get("cycle"))), sort_keys=True) for r in done]
    assert len(set(keys)) == len(keys), f"{name}: a record appears twice in the journal"
    assert len(done) == full, f"{name}: {len(done)} journaled records against {full} uninterrupted"
    print(f"{name}: resumed to the same {', '.join(key)}; {len(done)} records, none twice")


kill_and_resume("fit-growth",
                ["fit-growth", "--time-step", "0.25", "--global-evaluations", "10", "--local-evaluations", "6",
                 "--map-points", "3", "--profile-points", "3", "--figure", "", "--quiet"],
                ["chi2", "estimates", "terms"], "g.h5", "g.json")

# A short gel curve (0.5 um at 50 nm/s, held 20 s, 2 Hz), fitted with a coarse FE mesh.
run(["forward", "indentation", "--output", "gel.csv", "--K0", "1e-3", "--mu", "100", "--lambda", "100",
     "--depth", "0.5", "--ramp-rate", "0.05", "--hold", "20", "--rate-hz", "2", "--approach", "0"])
kill_and_resume("fit-permeability (fe)",
                ["fit-permeability", "gel.csv", "--config", os.path.join(source, "configs", "gel.prm"), "--fidelity", "fe", "--element", "1", "--sample-radius", "40",
                 "--thickness", "40", "--scan-points", "3", "--max-iterations", "4", "--profile-points", "0", "--figure", "", "--quiet",
                 "--contact-point", "depth", "--baseline", "none"],
                ["estimates"], "p.h5", "p.json")
print("kill and resume: ok")
