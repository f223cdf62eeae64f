#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal fit-permeability --each`: every curve fitted on its own. The figures: a
small panel per curve (measured and fitted, in units of the measured peak force; a failed curve
shows its message) and the K0 of each curve with its 95 % interval beside the group's geometric mean
and the 95 % interval of that mean. The tables: one row per curve (status, model, estimates with
their intervals, RMS, lag-1 autocorrelation, notes, message) and the group statistics.
Usage: permeability_each.py RESULT.h5 FIGURE.png"""
import math

import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, interval, lines, number, text

RESULT_TYPE = "fit-permeability --each"
COLUMNS = 6


def recognises(f):
    return "rows" in f and "group_statistics" in f and "counts" in f


def rows(f):
    return [f["rows"][k] for k in sorted(f["rows"])]


def label(row):
    a = row.attrs
    file, curve = text(a["file"]), text(a["curve"])
    name = file.rsplit("/", 1)[-1]
    return name if curve in ("", file) else f"{name}: {curve}"


def k0(row):
    """K0 with its interval, or None."""
    if "estimates" not in row or "K0" not in row["estimates"]:
        return None
    a = row["estimates"]["K0"].attrs
    return float(a["value"]), float(a["lower95"]), float(a["upper95"])


def draw_curves(f):
    rs = rows(f)
    n = len(rs)
    columns = min(COLUMNS, n)
    lines_ = math.ceil(n / columns)
    fig, axes = plt.subplots(lines_, columns, figsize=(2.6 * columns, 2.2 * lines_), squeeze=False)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    for ax, row in zip(axes.ravel(), rs):
        a = row.attrs
        status = text(a["status"])
        ax.set_title(label(row), fontsize=7)
        ax.tick_params(labelsize=6)
        if "figure" not in row:
            ax.text(0.5, 0.5, "\n".join(["failed:"] + [text(a["message"])[i:i + 40] for i in range(0, 160, 40)]),
                    ha="center", va="center", fontsize=5, transform=ax.transAxes, color="tab:red")
            ax.set_xticks([]), ax.set_yticks([])
            continue
        g = row["figure"]
        ax.plot(g["time_s"][()], g["data"][()], ".", ms=1.5, color="0.5")
        ax.plot(g["time_s"][()], g["model"][()], "-", lw=1, color="tab:orange")
        k = k0(row)
        note = f"K0 {number(k[0], 3)}" if k else text(a["model"])
        ax.text(0.97, 0.95, f"{note}\nRMS {number(a['rms_percent'], 2)} %" + ("" if status == "fitted" else f"\n{status}"),
                ha="right", va="top", fontsize=6, transform=ax.transAxes)
    fig.supxlabel("time [s]", fontsize=8)
    fig.supylabel("force / measured peak", fontsize=8)
    fig.tight_layout()
    return fig


def draw_k0(f):
    rs = [(label(r), k0(r)) for r in rows(f) if k0(r) and text(r.attrs["status"]) == "fitted"]
    if not rs:
        return None
    fig, ax = plt.subplots(figsize=(7, 0.3 * len(rs) + 1.4))
    y = np.arange(len(rs))
    values = np.array([k[0] for _, k in rs])
    lower = np.array([k[1] for _, k in rs])
    upper = np.array([k[2] for _, k in rs])
    ax.errorbar(values, y, xerr=[values - lower, upper - values], fmt="o", ms=3, color="tab:blue", capsize=2)
    if "K0" in f["group_statistics"]:
        g = f["group_statistics"]["K0"].attrs
        if np.isfinite(float(g["lower95_of_mean"])):
            ax.axvspan(g["lower95_of_mean"], g["upper95_of_mean"], color="tab:orange", alpha=0.2,
                       label="95 % interval of the geometric mean")
        ax.axvline(g["mean"], color="tab:orange", label=f"geometric mean {number(g['mean'])} um^2")
        ax.legend(fontsize=7, loc="best")
    ax.set_xscale("log")
    ax.set_yticks(y)
    ax.set_yticklabels([name for name, _ in rs], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("K0 [um^2] with its 95 % interval")
    fig.tight_layout()
    return fig


def figures(f):
    out = [("Each curve, measured and fitted", draw_curves(f))]
    k = draw_k0(f)
    if k is not None:
        out.append(("K0 of each curve and of the group", k))
    return out


def headline(f):
    n = f["counts"].attrs
    out = [f"{n['curves']} curves fitted on their own: {n['fitted']} fitted, {n['not_converged']} not converged, "
           f"{n['failed']} failed"]
    if "K0" in f["group_statistics"]:
        g = f["group_statistics"]["K0"].attrs
        out.append(f"K0 geometric mean {number(g['mean'])} um^2, 95 % interval of the mean "
                   f"{interval(g['lower95_of_mean'], g['upper95_of_mean'])}, SD {number(g['sd'], 3)} decades "
                   f"(n = {g['n']})")
    return out


def tables(f):
    names = []
    for r in rows(f):
        for name in (r["estimates"] if "estimates" in r else []):
            if name not in names:
                names.append(name)
    body = []
    for r in rows(f):
        a = r.attrs
        cells = [label(r), text(a["status"]), text(a["model"])]
        for name in names:
            if "estimates" in r and name in r["estimates"]:
                e = r["estimates"][name].attrs
                cells.append(f"{number(e['value'])} {interval(e['lower95'], e['upper95'])}")
            else:
                cells.append("–")
        cells += [number(a["rms_percent"], 3), number(a["lag1_autocorrelation"], 2),
                  "\n".join(lines(a["notes"])), text(a["message"])]
        body.append(cells)
    units = {}
    for r in rows(f):
        for name in (r["estimates"] if "estimates" in r else []):
            units[name] = text(r["estimates"][name].attrs["unit"])
    header = ["curve", "status", "model"] + [f"{n.replace('|', '/')} [{units[n]}]" for n in names] + \
             ["RMS [% of peak]", "lag-1 autocorrelation", "preparation", "message"]
    stats = []
    for name, g in f["group_statistics"].items():
        a = g.attrs
        stats.append([name.replace("|", "/"), text(a["scale"]), str(a["n"]), number(a["mean"]), text(a["unit"]),
                      f"{number(a['sd'], 3)} {text(a['sd_unit'])}", interval(a["lower95_of_mean"], a["upper95_of_mean"])])
    return [Table("curves", "Each curve's fit (estimates with their 95 % intervals)", header, body),
            Table("group-statistics", "Group statistics over the fitted curves (log scale: geometric mean, SD in "
                                      "decades; the 95 % interval of the mean from Student's t)",
                  ["estimate", "scale", "n", "mean", "unit", "SD", "95 % interval of the mean"], stats)]


def warnings(f):
    return [f"{label(r)}: {text(r.attrs['status'])}: {text(r.attrs['message'])}" for r in rows(f)
            if text(r.attrs["status"]) != "fitted"]


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
