#!/usr/bin/env python3
"""Results regression: the JSON summaries of the demo and of fits on the shared data against the
references in tests/regression/ (ctest `regression.summaries`).

Usage: regression_summaries.py JOINTCAL WORK SOURCE SHARED [--update] [--only NAME,...]

Numbers agree when |a - b| <= 1e-4 max(|a|, |b|) + 1e-6. Forward results (statistics, shape
metrics) agree to round-off; a fit stops at a relative tolerance of 1e-3 in its parameters, so a
change of the path to its optimum (a predictor, mixing, another order of sums) moves its other
outputs by up to ~1e-5 relative (measured: 5e-6 in a χ² term), while a change of the model or the
data moves them by more. Times, dates, versions, command lines, cost plans, the solver's and the
optimiser's counters (iterations, factorisations, evaluations) and rankings (ties within the
tolerance may swap; the indices they order are compared) are not compared. --update rewrites the
references.
"""
import json
import os
import subprocess
import sys

RTOL, ATOL = 1e-4, 1e-6
# Keys whose values describe the run, not its result.
IGNORED = {"seconds", "date", "version", "command_line", "journal", "resumed", "outputs", "identity", "resolved_parameters", "plan",
           "ranking"}
COUNTERS = ("iterations", "factorisations", "cutbacks", "halvings", "krylov", "evaluations")


def cases(work, source, shared):
    mesh = f"{shared}/humerus/humerus_mesh_17dpa_coarse.inp"
    return {
        "demo": (["demo", "--output", f"{work}/demo"], f"{work}/demo"),
        "fit-permeability-export": (
            ["fit-permeability", f"{source}/data/indentation/triboscan-export.txt", "--radius", "239", "--config",
             f"{source}/configs/gel.prm", "--output", f"{work}/fp.h5", "--summary", f"{work}/fit-permeability.json",
             "--figure", f"{work}/fp.png"],
            f"{work}/fit-permeability.json"),
        "fit-growth-shared": (
            ["fit-growth", "--mesh", mesh, "--targets", f"{shared}/morphometrics/humeri_morphometrics.csv",
             "--mean-maps", f"{shared}/maps/heatmap_means.h5", "--time-step", "0.05", "--global-evaluations", "40",
             "--local-evaluations", "40", "--map-points", "5", "--profile-points", "5", "--output", f"{work}/fg.h5",
             "--summary", f"{work}/fit-growth.json", "--figure", f"{work}/fg.png"],
            f"{work}/fit-growth.json"),
        "stats-shared": (
            ["stats", f"{shared}/morphometrics/humeri_morphometrics.csv", "--summary", f"{work}/stats.json"],
            f"{work}/stats.json"),
        "morphometrics-shared": (
            ["morphometrics", f"{shared}/maps/mean_surfaces.h5", "--dataset", "/humerus_DMSO/Location", "--output",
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


def differences(a, b, where, strip):
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            if k in IGNORED or k.endswith("_seconds") or any(c in k for c in COUNTERS):
                continue
            if k not in a or k not in b:
                out.append(f"{where}.{k}: only in the {'reference' if k in a else 'new run'}")
            else:
                out += differences(a[k], b[k], f"{where}.{k}", strip)
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: {len(a)} entries in the reference, {len(b)} now"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in differences(x, y, f"{where}[{i}]", strip)]
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str) or a is None or b is None:
        return [] if strip(a) == strip(b) else [f"{where}: {a!r} in the reference, {b!r} now"]
    if abs(a - b) <= RTOL * max(abs(a), abs(b)) + ATOL:
        return []
    return [f"{where}: {a!r} in the reference, {b!r} now (relative {abs(a - b) / max(abs(a), abs(b)):.2e})"]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    update = "--update" in sys.argv
    only = None
    if "--only" in sys.argv:
        only = sys.argv[sys.argv.index("--only") + 1].split(",")
        args.remove(sys.argv[sys.argv.index("--only") + 1])
    if len(args) != 4:
        sys.exit(__doc__)
    jointcal, work, source, shared = (os.path.abspath(a) for a in args)
    references = os.path.join(source, "tests", "regression")
    os.makedirs(work, exist_ok=True)
    # Paths differ between machines: compare them with the roots replaced.
    strip = lambda v: v.replace(work, "$WORK").replace(source, "$SOURCE").replace(shared, "$SHARED") \
        if isinstance(v, str) else v
    failed = []
    for name, (argv, output) in cases(work, source, shared).items():
        if only and name not in only:
            continue
        run = subprocess.run([jointcal] + argv, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if run.returncode not in (0, 1):
            failed.append(f"{name}: exit status {run.returncode}\n{run.stdout[-2000:]}")
            continue
        got = summaries(output)
        reference_dir = os.path.join(references, name)
        if update:
            os.makedirs(reference_dir, exist_ok=True)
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
