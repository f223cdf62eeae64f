#!/usr/bin/env python3
"""Figure of `jointcal fit-growth`: the chi2 map over (k_b, k_m) with every evaluation, the profiles
of chi2 along each parameter, predicted against measured metrics, and the predicted surface maps at
the estimate (beside the measured mean maps when the fit was given them).
Usage: growth_fit.py RESULT.h5 OUT.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

N_AZ, N_H = 209, 152
BIN = 2 * np.pi / N_AZ


def draw_map(ax, h, title):
    az = np.degrees(-np.pi + (np.arange(N_AZ) + 1) * BIN)
    y = np.arange(N_H) * BIN
    im = ax.pcolormesh(az, y, h.T, cmap="RdBu_r", vmin=-0.5, vmax=0.5, shading="nearest")
    ax.contour(az, y, np.nan_to_num(h.T), levels=[-0.2, 0.2], colors=["navy", "darkred"], linewidths=0.8)
    ax.set(title=title, xlabel="azimuth [deg] (lateral +90)", ylabel="proximo-distal")
    return im


def main(result, figure):
    with h5py.File(result, "r") as f:
        ev = {k: f["evaluations"][k][()] for k in ("log10_kb", "log10_km", "chi2", "failed")}
        est = dict(f["estimates"].attrs)
        chi_map = {k: f["chi2_map"][k][()] for k in ("log10_kb", "log10_km", "chi2")} if "chi2_map" in f else None
        profiles = {k: {d: f["profiles"][k][d][()] for d in ("log10_value", "chi2")} for k in f["profiles"]}
        targets = {k: f["targets"][k][()] for k in ("control_mean", "control_se", "gsk101_mean", "gsk101_se")}
        metrics = f["targets"].attrs["metrics"].split(",")
        best = int(np.nanargmin(np.where(ev["failed"] == 1, np.nan, ev["chi2"])))
        control = f["evaluations/control_metrics"][()].reshape(-1, 4)[best]
        gsk = f["evaluations/gsk101_metrics"][()].reshape(-1, 4)[best]
        maps = {g: f["predicted_maps"][g][()].reshape(N_AZ, N_H) for g in ("control", "gsk101")}
        inputs = dict(f["inputs"].attrs)
    measured = {}
    if inputs.get("mean_maps"):
        with h5py.File(inputs["mean_maps"], "r") as m:
            measured = {"control": m["DMSO_HeatmapMean"][()], "gsk101": m["GSK_HeatmapMean"][()]}

    rows = 3 if measured else 2
    fig = plt.figure(figsize=(15, 4.6 * rows))
    ax = fig.add_subplot(rows, 3, 1)
    if chi_map is not None:
        z = chi_map["chi2"].reshape(len(chi_map["log10_kb"]), len(chi_map["log10_km"]))
        c = ax.contourf(chi_map["log10_kb"], chi_map["log10_km"], np.log10(z.T), levels=20, cmap="viridis")
        fig.colorbar(c, ax=ax, label="log10 chi2")
    ok = ev["failed"] == 0
    ax.plot(ev["log10_kb"][ok], ev["log10_km"][ok], "w.", ms=2)
    ax.plot(ev["log10_kb"][~ok], ev["log10_km"][~ok], "rx", ms=4, label="failed")
    ax.plot(np.log10(est["kb_per_s"]), np.log10(est["km_per_kPa_s"]), "r*", ms=12, label="estimate")
    ax.set(xlabel="log10 k_b [1/s]", ylabel="log10 k_m [1/(kPa s)]",
           title=f"{inputs['objective']} chi2 (min {est['chi2']:.4g}, {inputs['fidelity']})")
    ax.legend(fontsize=7)

    ax = fig.add_subplot(rows, 3, 2)
    for name, label in (("kb", "k_b [1/s]"), ("km", "k_m [1/(kPa s)]")):
        if name in profiles:
            p = profiles[name]
            ax.plot(p["log10_value"], p["chi2"] - est["chi2"], "o-", ms=3, label=f"log10 {label}")
    ax.axhline(3.84, color="grey", ls="--", lw=0.8, label="95 % (3.84)")
    ax.set(xlabel="log10 of the profiled parameter", ylabel="chi2 - chi2_min (other parameter minimised)",
           title="profiles", yscale="symlog")
    ax.set_ylim(bottom=-0.1)
    ax.legend(fontsize=7)

    ax = fig.add_subplot(rows, 3, 3)
    x = np.arange(4)
    ax.errorbar(x - 0.15, targets["control_mean"], yerr=targets["control_se"], fmt="o", color="C0", label="control measured")
    ax.plot(x - 0.05, control, "s", color="C0", mfc="none", label="control predicted")
    ax.errorbar(x + 0.05, targets["gsk101_mean"], yerr=targets["gsk101_se"], fmt="o", color="C3", label="GSK101 measured")
    ax.plot(x + 0.15, gsk, "s", color="C3", mfc="none", label="GSK101 predicted")
    ax.set_xticks(x, [m.replace("_epicondyle_", "\n") for m in metrics], fontsize=8)
    ax.set(title="metrics at the estimate (areas R^2, volumes R^3)")
    ax.legend(fontsize=7)

    for k, group in enumerate(("control", "gsk101")):
        im = draw_map(fig.add_subplot(rows, 3, 4 + k), maps[group], f"predicted {group}")
        if measured:
            draw_map(fig.add_subplot(rows, 3, 7 + k), measured[group], f"measured mean {group}")
    fig.colorbar(im, ax=fig.axes[-1], label="h")
    fig.tight_layout()
    fig.savefig(figure, dpi=100)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
