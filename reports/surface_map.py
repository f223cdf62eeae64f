#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal morphometrics`: the 2-D surface map with its +-0.2 contours and the
selected features (the figure), the features and every region beyond +-0.2 (tables).
Usage: surface_map.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, number, text

RESULT_TYPE = "morphometrics"
N_AZ, N_H = 209, 152
BIN = 2 * np.pi / N_AZ


def recognises(f):
    return "map" in f and "features" in f


def draw_map(ax, h, title):
    """A 209 x 152 map h (azimuth x height bins, NaN empty) with its +-0.2 contours."""
    az = np.degrees(-np.pi + (np.arange(N_AZ) + 1) * BIN)
    y = np.arange(N_H) * BIN
    h = np.asarray(h).reshape(N_AZ, N_H)
    im = ax.pcolormesh(az, y, h.T, cmap="RdBu_r", vmin=-0.5, vmax=0.5, shading="nearest")
    ax.contour(az, y, np.nan_to_num(h.T), levels=[-0.2, 0.2], colors=["navy", "darkred"], linewidths=0.8)
    ax.set(title=title, xlabel="azimuth [deg] (lateral +90, medial -90)", ylabel="proximo-distal (3 = cap base)")
    return im


def figures(f):
    features = {k: dict(g.attrs) for k, g in f["features"].items()}
    fig, ax = plt.subplots(figsize=(9, 5))
    im = draw_map(ax, f["map/h"][()], "normalised distance to the reference bullet")
    for name, a in features.items():
        if a["found"]:
            ax.plot(a["centroid_azimuth_deg"], a["centroid_height"], "k+")
            ax.annotate(f" {name.replace('_', ' ')}\n area {a['area']:.3f}, vol {a['volume']:.3f}",
                        (a["centroid_azimuth_deg"], a["centroid_height"]), fontsize=8)
    ax.axhline(3.0, color="grey", lw=0.5)
    fig.colorbar(im, ax=ax, label="h = (distance - R)/R")
    fig.tight_layout()
    return [("The surface map with its +-0.2 contours and the selected features", fig)]


def tables(f):
    rows = []
    for name, g in f["features"].items():
        a = g.attrs
        found = bool(a["found"])
        rows.append([name, "yes" if found else "absent (area 0, volume 0)", number(a["level"]), number(a["area"]),
                     number(a["volume"]), number(a["centroid_azimuth_deg"]), number(a["centroid_height"])])
    frame = [[k, number(v)] for k, v in f["frame"].attrs.items()] if "frame" in f else []
    result = [Table("features", "Features (areas in R^2, volumes in R^3 of the fitted radius R)",
                    ["feature", "found", "level", "area", "volume", "azimuth [deg]", "height"], rows),
              Table("frame", "Frame of the map", ["", ""], frame)]
    r = f["regions"]
    if "area" in r:
        names = [n.strip() for n in text(r.attrs["chosen_as"]).split("(")[1].split(")")[0].split(",")]
        cells = zip(r["level"][()], r["centroid_azimuth_deg"][()], r["centroid_height"][()], r["area"][()],
                    r["volume"][()], r["candidate"][()], r["touches_proximal_edge"][()], r["chosen_as"][()])
        region_rows = [[number(l), number(a), number(h), number(s), number(v), "yes" if c else "no",
                        "yes" if e else "no", names[k] if k >= 0 else ""] for l, a, h, s, v, c, e, k in cells]
        result.append(Table("regions", "Regions beyond +-0.2",
                            ["level", "azimuth [deg]", "height", "area", "volume", "candidate",
                             "touches the proximal edge", "chosen as"], region_rows))
    return result


def warnings(f):
    return [f"{name}: absent (counts as area 0, volume 0)" for name, g in f["features"].items() if not g.attrs["found"]]


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
