#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal forward indentation --result F.h5`: the curve as written (force and
depth against time, force against depth; the figure) and its samples' extremes (table).
Usage: forward_indentation.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt

import figure_file
from report_parts import Table, number, text

RESULT_TYPE = "forward indentation"


def recognises(f):
    return "curve" in f and "settings" in f["inputs"].attrs


def figures(f):
    c = f["curve"]
    t, d, force = c["time_s"][()], c["depth_um"][()], c["force_uN"][()]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    ax[0].plot(t, force, lw=0.8)
    ax[0].set(xlabel="time [s]", ylabel="force [uN]", title=f"curve {text(c.attrs['name'])}")
    ax[1].plot(t, d, lw=0.8)
    ax[1].set(xlabel="time [s]", ylabel="depth as recorded [um]")
    ax[2].plot(d, force, lw=0.8)
    ax[2].set(xlabel="depth as recorded [um]", ylabel="force [uN]")
    fig.tight_layout()
    return [("The curve as written: force and depth against time, force against depth", fig)]


def tables(f):
    c = f["curve"]
    t, force = c["time_s"][()], c["force_uN"][()]
    rows = [["samples", str(len(t))], ["duration [s]", number(t[-1] - t[0])], ["peak force [uN]", number(force.max())],
            ["largest depth [um]", number(c["depth_um"][()].max())]]
    settings = [[item] for item in text(f["inputs"].attrs["settings"]).split("; ")]
    return [Table("curve", "The curve", ["", ""], rows), Table("settings", "Generator settings", [""], settings)]


def warnings(f):
    return []


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
