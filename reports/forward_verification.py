#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal forward verify NAME --output DIR` (DIR/NAME.h5): the scene's scalars
and the pore pressure at every output time (the figure), the checks against the exact solution and
the output times (tables).  Usage: forward_verification.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, number, text

RESULT_TYPE = "forward verify"
NOT_SCALARS = ("time_s", "displacement_dofs")


def recognises(f):
    return "steps" in f and "scene" in f["inputs"].attrs


def steps(f):
    return [f["steps"][k] for k in sorted(f["steps"])]


def figures(f):
    outputs = steps(f)
    if not outputs:
        return []
    t = [s.attrs["time_s"] for s in outputs]
    scalars = [k for k in outputs[0].attrs if k not in NOT_SCALARS]
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.2))
    for k in scalars:
        ax[0].plot(t, [s.attrs[k] for s in outputs], "o-", ms=4, label=k)
    ax[0].set(xlabel="time [s]", title=f"{text(f['inputs'].attrs['scene'])}: scalars at the output times")
    if scalars:
        ax[0].legend(fontsize=7)
    for s in outputs:
        p = np.sort(s["pressure_kPa"][()])
        ax[1].plot(np.linspace(0, 1, len(p)), p, label=f"t = {s.attrs['time_s']:.4g} s")
    ax[1].set(xlabel="fraction of the quadrature points", ylabel="pore pressure [kPa], sorted",
              title="pore pressure at each output time")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    return [("The scene's scalars and the distribution of the pore pressure at every output time", fig)]


def tables(f):
    result = []
    if "checks" in f:
        c = f["checks"]
        rows = [[text(g.attrs["quantity"]), number(g.attrs["error"], 3), number(g.attrs["tolerance"], 2),
                 "ok" if g.attrs["passed"] else "FAILED"] for _, g in sorted(c.items())]
        result.append(Table("checks", "Errors against the exact solution", ["quantity", "error", "tolerance", ""], rows))
        result.append(Table("cost", "Cost", ["", ""], [[k, number(v)] for k, v in c.attrs.items()]))
    outputs = steps(f)
    keys = list(outputs[0].attrs) if outputs else []
    result.append(Table("steps", "Output times", keys, [[number(s.attrs[k]) for k in keys] for s in outputs]))
    return result


def warnings(f):
    if "checks" not in f:
        return ["the file has no checks (written before they were recorded, or the run stopped)"]
    return [f"FAILED: {text(g.attrs['quantity'])}" for g in f["checks"].values() if not g.attrs["passed"]]


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
