#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal tradeoff humerus`: the shape metrics of one (k_b, k_m) at every growth
level beside its cost (the figure), and the levels' metrics and differences from the most faithful
(table).  Usage: tradeoff_humerus.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, number, text

RESULT_TYPE = "tradeoff humerus"
METRICS = "lateral_epicondyle_area,lateral_epicondyle_volume,medial_epicondyle_area,medial_epicondyle_volume"


def recognises(f):
    return "levels" in f and "horizon_cycles" in f["inputs"].attrs


def levels(f):
    return sorted(f["levels"].items(), key=lambda kv: kv[1].attrs["order"])


def metric_names(f):
    return text(f["levels"].attrs.get("metrics", METRICS)).split(",")


def figures(f):
    chosen = levels(f)
    names = metric_names(f)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    x = np.arange(len(names))
    width = 0.8 / len(chosen)
    for k, (level, g) in enumerate(chosen):
        for a, group in zip(ax[:2], ("control", "gsk101")):
            a.bar(x + (k - (len(chosen) - 1) / 2) * width, g[f"{group}_metrics"][()], width, label=level)
    for a, group in zip(ax[:2], ("control", "gsk101")):
        a.set_xticks(x, [m.replace("_epicondyle_", "\n") for m in names], fontsize=8)
        a.set(title=f"{group} metrics (areas R^2, volumes R^3)")
        a.legend(fontsize=8)
    seconds = [g.attrs["seconds"] for _, g in chosen]
    difference = [g.attrs["largest_difference_se"] for _, g in chosen]
    ax[2].semilogx(seconds, difference, "o")
    for (level, _), s, d in zip(chosen, seconds, difference):
        ax[2].annotate(f" {level}", (s, d))
    ax[2].set(xlabel="wall time [s]", ylabel=f"largest |difference| from {chosen[-1][0]} [SE]",
              title="cost and accuracy")
    ax[2].grid(alpha=0.3, which="both")
    fig.tight_layout()
    return [("The metrics at every level, and each level's difference from the most faithful against its cost", fig)]


def tables(f):
    names = metric_names(f)
    rows = [[level, number(g.attrs["seconds"], 3), number(g.attrs["largest_difference_se"], 3)]
            + [number(v) for v in g["control_metrics"][()]] + [number(v) for v in g["gsk101_metrics"][()]]
            for level, g in levels(f)]
    header = ["level", "time [s]", "largest |difference| [SE]"] + [f"control {m}" for m in names] \
        + [f"gsk101 {m}" for m in names]
    a = f["inputs"].attrs
    rates = [["k_b [1/s]", number(a["kb_per_s"])], ["k_m [1/(kPa s)]", number(a["km_per_kPa_s"])],
             ["horizon S [cycles]", number(a["horizon_cycles"])], ["response cycles [s]", number(a["response_seconds"], 3)]]
    return [Table("rates", "Growth rates compared", ["", ""], rates),
            Table("levels", "Metrics and cost of every level (differences from the last level in measured SEs)",
                  header, rows)]


def warnings(f):
    return []


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
