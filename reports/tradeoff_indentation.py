#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal tradeoff indentation`: the curve at every level, the error of each
against the reference over time, and error against cost (the figure), and the levels' cost and
accuracy (table).  Usage: tradeoff_indentation.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, number, text

RESULT_TYPE = "tradeoff indentation"


def recognises(f):
    return "levels" in f and "time_s" in f


def levels(f):
    return sorted(f["levels"].items(), key=lambda kv: kv[1].attrs["order"])


def figures(f):
    t = f["time_s"][()]
    curves = [(name, g["force_nN"][()], dict(g.attrs)) for name, g in levels(f)]
    ref = curves[-1][1]
    peak = np.argmax(ref)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for name, force, attrs in curves:
        ax[0].plot(t, force / force[peak], label=name)
        if name != curves[-1][0]:
            g, g_ref = force / force[peak], ref / ref[peak]
            ax[1].plot(t, 100 * (g * np.dot(g, g_ref) / np.dot(g, g) - g_ref), label=name)
            ax[2].loglog(attrs["seconds"], 100 * attrs["shape_error"], "o")
            ax[2].annotate(f" {name}\n bias {attrs['log10_K0_bias']:+.3f}", (attrs["seconds"], 100 * attrs["shape_error"]))
    ax[0].set(xlabel="time from contact [s]", ylabel="force / peak force [-]", title="curves")
    ax[1].set(xlabel="time from contact [s]", ylabel="shape error after the peak factor [% of peak]", title=f"against {curves[-1][0]}")
    ax[2].set(xlabel="wall time per curve [s]", ylabel="largest shape error [% of peak]",
              title="cost and accuracy (bias in log10 K0)")
    for a in ax[:2]:
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    ax[2].grid(alpha=0.3, which="both")
    fig.tight_layout()
    return [("The curve at every level, its shape error against the reference, and error against cost", fig)]


def tables(f):
    chosen = levels(f)
    rows = []
    for name, g in chosen:
        a = g.attrs
        reference = name == chosen[-1][0]
        rows.append([name, text(a["description"]), number(a["seconds"], 3), str(a["dofs"]),
                     "reference" if reference else number(100 * a["force_error"], 3),
                     "reference" if reference else number(100 * a["shape_error"], 3),
                     "reference" if reference else f"{a['log10_K0_bias']:+.4f}"])
    return [Table("levels", "Cost and accuracy of every level (errors: largest over the curve, % of the reference "
                            "peak force; bias of a peak-normalised fit to the reference)",
                  ["level", "what", "time per curve [s]", "dofs", "force error [%]", "shape error [%]",
                   "log10 K0 bias"], rows)]


def warnings(f):
    return []


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
