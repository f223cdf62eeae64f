#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Results regression: the JSON summaries of the demo and of fits on the reference data (data/) against the
references in tests/regression/ (ctest `regression.summaries`).

Usage: regression_summaries.py JOINTCAL WORK SOURCE [--update] [--only NAME,...]

Numbers agree when |a - b| <= rtol max(|a|, |b|) + 1e-6, with rtol stated per field from what
determines it:
- 1e-4 by default. Forward results (statistics, shape metrics) agree to round-off; a fit's other
  outputs (its χ² and terms, the predicted metrics) are stationary at a determined optimum, so a
  change of the path to it (a predictor, mixing, another order of sums, another CPU's last digits)
  moves them by up to ~1e-5 relative (measured: 5e-6 in a χ² term), while a change of the model or
  the data moves them by more.
- The growth fit (`fit-growth`): its estimates' values ln(10) 1e-3 = 2.3e-3 (its searches stop at
  1e-3 decades in log10 k_b and k_m); the ends of its 95 % intervals ln(10) 1e-2 = 2.3e-2 (each end
  is bisected between profile points down to 1e-2 decades, then interpolated).
- A fit that reports a free parameter as not identified (its 95 % interval open at both ends) has no
  unique estimate: its search may end anywhere along the valley the data leave undetermined (k_b of
  the growth fit). The same holds for each hypothesis of `compare` (a growth fit each), and for one
  run without profiles, which cannot tell (the demo's comparison). Then no estimate's value is compared but the combination the data do determine
  (`estimates.combination`), nor anything evaluated at the estimate (`terms`, `metrics`,
  `predicted`, `map_rms_difference`; and with α free the floor, then the least over the points the
  search happened to evaluate; with α = 0 it is fixed by the data, the GSK101 lateral terms): between two paths to the same χ² (within 1e-6 of it) they
  differed by 5e-4 in a metric and 5e-3 in a χ² term. χ² itself, the degrees of freedom, the floor
  and the intervals, properties of the profiles rather than of one point, are compared.
A fit's p-value (`p_value`, and a nested test's `likelihood_ratio_p`, `scaled_f_p`) is not compared (a function of χ² and the degrees of freedom, which are: at χ² = 368 a
change of 1e-5 in χ² moves p by 2e-3). Sentences (`findings`) are compared with their numbers
masked: their numbers are the structured fields', compared there with their own tolerances. Times,
dates, versions, command lines, cost plans, the solver's and the optimiser's counters (iterations,
factorisations, evaluations) and rankings (ties within the tolerance may swap; the indices they
order are compared) are not compared. --update rewrites the references.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

RTOL, ATOL = 1e-4, 1e-6
# rtol of the fields of a command's summary that the default does not suit (see above): by the
# field's key, wherever it lies in the summary.
FIT_RTOL, INTERVAL_RTOL = math.log(10) * 1e-3, math.log(10) * 1e-2
GROWTH_FIT_RTOL = {"value": FIT_RTOL, "interval95": INTERVAL_RTOL, "lower95": INTERVAL_RTOL, "upper95": INTERVAL_RTOL}
FIELD_RTOL = {"fit-growth": GROWTH_FIT_RTOL, "compare": GROWTH_FIT_RTOL}
# What a fit with an unidentified parameter evaluates at its (not unique) estimate.
AT_THE_ESTIMATE = ("terms", "metrics", "predicted", "map_rms_difference", "map_rms", "gsk101_lateral_area")
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
# Keys whose values describe the run, not its result.
IGNORED = {"seconds", "date", "version", "command_line", "journal", "resumed", "outputs", "identity", "resolved_parameters", "plan",
           "ranking", "p_value", "likelihood_ratio_p", "scaled_f_p"}
SENTENCES = {"findings", "reading"}
COUNTERS = ("iterations", "factorisations", "cutbacks", "halvings", "krylov", "evaluations")


def cases(work, source):
    data = f"{source}/data"
    mesh = f"{data}/humerus/humerus_mesh_17dpa_coarse.inp"
    return {
        "demo": (["demo", "--output", f"{work}/demo"], f"{work}/demo"),
        "fit-permeability-export": (
            ["fit-permeability", f"{source}/data/indentation/triboscan-export.txt", "--radius", "239", "--config",
             f"{source}/configs/gel.prm", "--output", f"{work}/fp.h5", "--summary", f"{work}/fit-permeability.json",
             "--figure", f"{work}/fp.png"],
            f"{work}/fit-permeability.json"),
        "fit-growth-data": (
            ["fit-growth", "--mesh", mesh, "--targets", f"{data}/morphometrics/humeri_morphometrics.csv",
             "--mean-maps", f"{data}/maps/heatmap_means.h5", "--time-step", "0.05", "--global-evaluations", "40",
             "--local-evaluations", "40", "--map-points", "5", "--profile-points", "5", "--output", f"{work}/fg.h5",
             "--summary", f"{work}/fit-growth.json", "--figure", f"{work}/fg.png"],
            f"{work}/fit-growth.json"),
        "stats-data": (
            ["stats", f"{data}/morphometrics/humeri_morphometrics.csv", "--summary", f"{work}/stats.json"],
            f"{work}/stats.json"),
        "morphometrics-data": (
            ["morphometrics", f"{data}/maps/mean_surfaces.h5", "--dataset", "/humerus_DMSO/Location", "--output",
             f"{work}/m.h5", "--summary", f"{work}/morphometrics.json", "--figure", f"{work}/m.png"],
            f"{work}/morphometrics.json"),
    }


def summaries(path):
    """{name: summary} of one JSON file or of every JSON file under a directory."""
    if os.path.isfile(path):
        return {os.path.basename(path): json.load(open(path))}
    found = {}
    for root, _, files in os.walk(path):
        for f in sorted(files):
            if f.endswith(".json"):
                found[os.path.relpath(os.path.join(root, f), path)] = json.load(open(os.path.join(root, f)))
    return found


def deep(value, strip):
    """The value with strip applied to every string in it."""
    if isinstance(value, dict):
        return {k: deep(v, strip) for k, v in value.items()}
    if isinstance(value, list):
        return [deep(v, strip) for v in value]
    return strip(value)


def not_identified(estimate):
    """An estimate whose 95 % interval is open at both ends (fit-growth: interval95.open_*; compare:
    open_* beside lower95 and upper95), or that has no interval (a comparison without profiles)."""
    if not isinstance(estimate, dict):
        return False
    if estimate.get("free") is False:  # a fixed parameter (α = 0)
        return False
    if isinstance(estimate.get("interval95"), dict):
        interval = estimate["interval95"]
    elif "lower95" in estimate:
        interval = estimate
    else:  # an estimate without an interval: a run without profiles
        return "value" in estimate and "unit" in estimate
    # Open at one end only (a bound, e.g. k_b < 6e-4): a case with one must not be added without a
    # rule for it, since its value lies in the flat part of the profile too.
    return interval.get("open_below") is True and interval.get("open_above") is True


def without_value(parameter):
    """An estimate or free parameter without its value."""
    return {f: x for f, x in parameter.items() if f != "value"} if isinstance(parameter, dict) else parameter


def determined(summary):
    """The summary without what a fit with an unidentified parameter does not determine (see above);
    for a comparison, each hypothesis's fit so."""
    if not isinstance(summary, dict):
        return summary
    if isinstance(summary.get("hypotheses"), dict):
        summary = dict(summary, hypotheses={k: determined(h) for k, h in summary["hypotheses"].items()})
    estimates = summary["estimates"] if isinstance(summary.get("estimates"), dict) else {}
    free = summary.get("free_parameters")  # fit-growth: a list of named entries; compare: a dict by name
    named = free if isinstance(free, dict) else \
        {p.get("name"): p for p in free if isinstance(p, dict)} if isinstance(free, list) else {}
    if not any(not_identified(p) for p in [*estimates.values(), *named.values()]):
        return summary
    out = {k: v for k, v in summary.items() if k not in AT_THE_ESTIMATE and not (k == "floor" and "alpha" in named)}
    if estimates:
        out["estimates"] = {k: e if k == "combination" else without_value(e) for k, e in estimates.items()}
    if isinstance(free, list):
        out["free_parameters"] = [without_value(p) for p in free]
    elif isinstance(free, dict):
        out["free_parameters"] = {k: without_value(p) for k, p in free.items()}
    return out


def differences(a, b, where, strip, rtol=RTOL, tolerances=None):
    """The differences of b from the reference a; tolerances: rtol by key (FIELD_RTOL)."""
    if tolerances is None:
        tolerances = FIELD_RTOL.get(a.get("command"), {}) if isinstance(a, dict) else {}
        a, b = determined(a), determined(b)
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            if k in IGNORED or k.endswith("_seconds") or any(c in k for c in COUNTERS):
                continue
            if k not in a or k not in b:
                out.append(f"{where}.{k}: only in the {'reference' if k in a else 'new run'}")
            elif k in SENTENCES:
                mask = lambda v: deep(v, lambda x: NUMBER.sub("#", strip(x)) if isinstance(x, str) else x)
                out += differences(mask(a[k]), mask(b[k]), f"{where}.{k}", strip, rtol, {})
            else:
                out += differences(a[k], b[k], f"{where}.{k}", strip, tolerances.get(k, rtol), tolerances)
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: {len(a)} entries in the reference, {len(b)} now"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in differences(x, y, f"{where}[{i}]", strip, rtol, tolerances)]
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str) or a is None or b is None:
        return [] if strip(a) == strip(b) else [f"{where}: {a!r} in the reference, {b!r} now"]
    if abs(a - b) <= rtol * max(abs(a), abs(b)) + ATOL:
        return []
    return [f"{where}: {a!r} in the reference, {b!r} now (relative {abs(a - b) / max(abs(a), abs(b)):.2e}, "
            f"tolerance {rtol:.1e})"]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    update = "--update" in sys.argv
    only = None
    if "--only" in sys.argv:
        only = sys.argv[sys.argv.index("--only") + 1].split(",")
        args.remove(sys.argv[sys.argv.index("--only") + 1])
    if len(args) != 3:
        sys.exit(__doc__)
    jointcal, work, source = (os.path.abspath(a) for a in args)
    references = os.path.join(source, "tests", "regression")
    os.makedirs(work, exist_ok=True)
    # Paths differ between machines: compare them with the roots replaced.
    strip = lambda v: v.replace(work, "$WORK").replace(source, "$SOURCE") \
        if isinstance(v, str) else v
    failed = []
    for name, (argv, output) in cases(work, source).items():
        if only and name not in only:
            continue
        if os.path.isdir(output):  # a previous run's summaries are not this run's
            shutil.rmtree(output)
        elif os.path.exists(output):
            os.remove(output)
        run = subprocess.run([jointcal] + argv, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if run.returncode not in (0, 1):
            failed.append(f"{name}: exit status {run.returncode}\n{run.stdout[-2000:]}")
            continue
        got = summaries(output)
        reference_dir = os.path.join(references, name)
        if update:
            os.makedirs(reference_dir, exist_ok=True)
            for stale in set(os.listdir(reference_dir)) - {f.replace(os.sep, "__") for f in got}:
                os.remove(os.path.join(reference_dir, stale))  # a summary the case no longer writes
            for f, s in got.items():
                target = os.path.join(reference_dir, f.replace(os.sep, "__"))
                with open(target, "w") as out:
                    json.dump(deep(s, strip), out, indent=1, sort_keys=True)
            print(f"{name}: {len(got)} reference summaries written")
            continue
        expected = {f.replace("__", os.sep): json.load(open(os.path.join(reference_dir, f)))
                    for f in sorted(os.listdir(reference_dir))}
        if set(expected) != set(got):
            failed.append(f"{name}: summaries {sorted(expected)} expected, {sorted(got)} written")
            continue
        found = [d for f in sorted(got) for d in differences(expected[f], got[f], f, strip)]
        print(f"{name}: {len(got)} summaries, {len(found)} differences")
        failed += [f"{name}: {d}" for d in found]
    for f in failed:
        print("FAILED", f)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
