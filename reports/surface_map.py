#!/usr/bin/env python3
"""Figure of `jointcal morphometrics`: the 2-D surface map with its +-0.2 contours and the selected
features.  Usage: surface_map.py RESULT.h5 OUT.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(result, figure):
    with h5py.File(result, "r") as f:
        az = f["map/azimuth_rad"][()]
        y = f["map/height"][()]
        h = f["map/h"][()].reshape(len(az), len(y))
        features = {k: dict(g.attrs) for k, g in f["features"].items()}
    fig, ax = plt.subplots(figsize=(9, 5))
    im = ax.pcolormesh(np.degrees(az), y, h.T, cmap="RdBu_r", vmin=-0.5, vmax=0.5, shading="nearest")
    ax.contour(np.degrees(az), y, h.T, levels=[-0.2, 0.2], colors=["navy", "darkred"], linewidths=1)
    for name, a in features.items():
        if a["found"]:
            ax.plot(a["centroid_azimuth_deg"], a["centroid_height"], "k+")
            ax.annotate(f" {name.replace('_', ' ')}\n area {a['area']:.3f}, vol {a['volume']:.3f}",
                        (a["centroid_azimuth_deg"], a["centroid_height"]), fontsize=8)
    ax.axhline(3.0, color="grey", lw=0.5)
    ax.set(xlabel="azimuth [deg] (lateral +90, medial -90)", ylabel="proximo-distal coordinate (3 = cap base)",
           title="normalised distance to the reference bullet")
    fig.colorbar(im, ax=ax, label="h = (distance - R)/R")
    fig.tight_layout()
    fig.savefig(figure, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
