#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal forward humerus`: the pore pressure and displacement at the tracked
points over the cycle, the end-of-cycle displacement on the surface and the growth stretch
(the figure), and the cost and extremes of the cycle (tables).
Usage: forward_humerus.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, number, text

RESULT_TYPE = "forward humerus"


def recognises(f):
    return "surface" in f and "tracked" in f


def figures(f):
    tr = f["tracked"]
    names = text(tr.attrs["points"]).split(", ")
    t = tr["time_s"][()]
    fig, ax = plt.subplots(1, 4, figsize=(20, 4.5))
    for k, name in enumerate(names):
        ax[0].plot(t, tr[f"pressure_kPa_{k}"][()], label=name)
        ax[1].plot(t, tr[f"displacement_norm_um_{k}"][()], label=name)
    ax[0].set(xlabel="time [s]", ylabel="pore pressure [kPa]", title="tracked points")
    ax[1].set(xlabel="time [s]", ylabel="|u| [um]", title="tracked points", yscale="log")
    for a in ax[:2]:
        a.legend(fontsize=7)
    x = f["surface/reference_um"][()].reshape(-1, 3)
    u = np.linalg.norm(f["surface/displacement_um"][()].reshape(-1, 3), axis=1)
    order = np.argsort(x[:, 1])
    s = ax[2].scatter(x[order, 0], x[order, 2], c=u[order], s=4, cmap="viridis")
    fig.colorbar(s, ax=ax[2], label="|u| at the end of the cycle [um]")
    ax[2].set(xlabel="x [um]", ylabel="z [um]", title="surface (seen along y)", aspect="equal")
    q = f["growth/quadrature_points_um"][()].reshape(-1, 3)
    theta = f["growth/theta"][()] - 1
    s = ax[3].scatter(q[:, 0], q[:, 2], c=theta, s=2, cmap="magma")
    fig.colorbar(s, ax=ax[3], label="theta - 1")
    ax[3].set(xlabel="x [um]", ylabel="z [um]", title="growth stretch (quadrature points)", aspect="equal")
    fig.tight_layout()
    return [("Tracked points over the cycle, the surface displacement and the growth stretch at its end", fig)]


def tables(f):
    u = np.linalg.norm(f["surface/displacement_um"][()].reshape(-1, 3), axis=1)
    extremes = [["largest |u| on the surface at the end of the cycle [um]", number(u.max())],
                ["largest theta - 1", number((f["growth/theta"][()] - 1).max())],
                ["largest integral of <p> dt [kPa s]", number(f["growth/stimulus_integral_kPa_s"][()].max())]]
    cost = [[k, number(v)] for k, v in f["statistics"].attrs.items()]
    return [Table("extremes", "The cycle", ["", ""], extremes), Table("cost", "Cost", ["", ""], cost)]


def warnings(f):
    return []


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
