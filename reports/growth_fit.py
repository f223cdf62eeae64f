#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal fit-growth`: the figure (the chi2 map over (k_b, k_m) with every
evaluation, the profiles of chi2 along each parameter, predicted against measured metrics, the
predicted surface maps at the estimate beside the measured mean maps when the fit was given them),
the estimates with their profile intervals, the chi2 terms and what the data determine. A fit with
free load parameters adds the profile of chi2 along each and the predicted (configured and fitted
loading) and measured control maps with both loadings' patch paths drawn on them.
Usage: growth_fit.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, chi2_quality, lines, number, text
from surface_map import draw_map

RESULT_TYPE = "fit-growth"


def recognises(f):
    return "predicted_maps" in f and "targets" in f


def best_evaluation(f):
    ev = f["evaluations"]
    return int(np.nanargmin(np.where(ev["failed"][()] == 1, np.nan, ev["chi2"][()])))


def figures(f):
    ev = {k: f["evaluations"][k][()] for k in ("log10_kb", "log10_km", "chi2", "failed")}
    est = dict(f["estimates"].attrs)
    inputs = dict(f["inputs"].attrs)
    targets = {k: f["targets"][k][()] for k in ("control_mean", "control_se", "gsk101_mean", "gsk101_se")}
    metrics = text(f["targets"].attrs["metrics"]).split(",")
    best = best_evaluation(f)
    control = f["evaluations/control_metrics"][()].reshape(-1, 4)[best]
    gsk = f["evaluations/gsk101_metrics"][()].reshape(-1, 4)[best]
    measured = f["measured_maps"] if "measured_maps" in f else None

    rows = 3 if measured is not None else 2
    fig = plt.figure(figsize=(15, 4.6 * rows))
    ax = fig.add_subplot(rows, 3, 1)
    if "chi2_map" in f:
        m = {k: f["chi2_map"][k][()] for k in ("log10_kb", "log10_km", "chi2")}
        z = m["chi2"].reshape(len(m["log10_kb"]), len(m["log10_km"]))
        c = ax.contourf(m["log10_kb"], m["log10_km"], np.log10(z.T), levels=20, cmap="viridis")
        fig.colorbar(c, ax=ax, label="log10 chi2")
    ok = ev["failed"] == 0
    ax.plot(ev["log10_kb"][ok], ev["log10_km"][ok], "w.", ms=2)
    ax.plot(ev["log10_kb"][~ok], ev["log10_km"][~ok], "rx", ms=4, label="failed")
    ax.plot(np.log10(est["kb_per_s"]), np.log10(est["km_per_kPa_s"]), "r*", ms=12, label="estimate")
    ax.set(xlabel="log10 k_b [1/s]", ylabel="log10 k_m [1/(kPa s)]",
           title=f"{text(inputs['objective'])} chi2 (min {est['chi2']:.4g}, {text(inputs['fidelity'])})")
    ax.legend(fontsize=7)

    ax = fig.add_subplot(rows, 3, 2)
    for name, label in (("kb", "k_b [1/s]"), ("km", "k_m [1/(kPa s)]"),
                        ("combination", "S k_m/(1 + S k_b t) [1/(kPa s)]")):
        if name in f["profiles"]:
            p = f["profiles"][name]
            ax.plot(p["log10_value"][()], p["chi2"][()] - est["chi2"], "o-", ms=3, label=f"log10 {label}")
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
        im = draw_map(fig.add_subplot(rows, 3, 4 + k), f["predicted_maps"][group][()], f"predicted {group}")
        if measured is not None:
            draw_map(fig.add_subplot(rows, 3, 7 + k), measured[group][()], f"measured mean {group}")
    fig.colorbar(im, ax=fig.axes[-1], label="h")
    fig.tight_layout()
    out = [("The chi2 map, the profiles, the metrics and the surface maps at the estimate", fig)]
    if "loading" in f:
        out.append(("The joint loading: chi2 along each free load parameter, and the maps with both loadings' "
                    "contact patch paths (dashed: configured, solid: fitted)", loading_figure(f, measured)))
    return out


def patch_path(values, names, side):
    """The path of a patch's centre in map coordinates: the great circle from its start to its end
    (FE frame: polar angle from +z, azimuth from +x), turned into the aligned frame (azimuth - 180 deg)
    and unwrapped as docs/morphometrics.md step 6, the head taken as the map's hemisphere."""
    v = dict(zip(names, values))
    ends = []
    for end in ("start", "end"):
        phi, theta = np.radians(v[f"{side}_polar_{end}"]), np.radians(v[f"{side}_azimuth_{end}"] - 180)
        ends.append(np.array([np.sin(phi) * np.cos(theta), np.sin(phi) * np.sin(theta), np.cos(phi)]))
    omega = np.arccos(np.clip(ends[0] @ ends[1], -1, 1))
    t = np.linspace(0, 1, 30)
    points = np.array([ends[0] if omega < 1e-9 else
                       (np.sin((1 - s) * omega) * ends[0] + np.sin(s * omega) * ends[1]) / np.sin(omega) for s in t])
    azimuth = np.degrees(np.arctan2(points[:, 1], points[:, 0]))
    z = points[:, 2]
    y = np.where(z >= 0, 3.0 + np.arcsin(np.clip(z, -1, 1)), 3.0 + z)  # cap: elevation; below it: shaft height
    seam = np.flatnonzero(np.abs(np.diff(azimuth)) > 180) + 1  # a path across the map's edge is drawn in two
    return np.insert(azimuth, seam, np.nan), np.insert(y, seam, np.nan)


def loading_figure(f, measured):
    g = f["loading"]
    free = text(g.attrs["free"]).split(",")
    units = text(g.attrs["units"]).split(",")
    names = text(g.attrs["loading_names"]).split(",")
    fig = plt.figure(figsize=(15, 9))
    ax = fig.add_subplot(2, 2, 1)
    values = g["evaluations/values"][()].reshape(-1, len(free))
    chi2 = g["evaluations/chi2"][()]
    for k, (name, unit) in enumerate(zip(free, units)):
        ax.plot(values[:, k], chi2, ".", color=f"C{k}", ms=4, label=f"{name} [{unit}]: every loading")
        if f"profile_{name}" in g:
            p = g[f"profile_{name}"]
            ax.plot(p["values"][()], p["chi2"][()], "o-", color=f"C{k}", ms=3, label=f"{name}: profile")
    ax.axhline(g.attrs["fitted_chi2"] + 3.84, color="grey", ls="--", lw=0.8, label="95 % (min + 3.84)")
    ax.set(xlabel="load parameter value", ylabel="chi2 (rates fitted at each loading)", yscale="log",
           title=f"load search: chi2 {g.attrs['configured_chi2']:.4g} (configured) -> {g.attrs['fitted_chi2']:.4g}")
    ax.legend(fontsize=7)
    maps = [(g["configured_maps/control"][()], "predicted control, configured loading"),
            (f["predicted_maps/control"][()], "predicted control, fitted loading")]
    if measured is not None:
        maps.append((measured["control"][()], "measured mean control"))
    for k, (h, title) in enumerate(maps):
        ax = fig.add_subplot(2, 2, 2 + k)
        im = draw_map(ax, h, title)
        for loading, style in (("configured_loading", "--"), ("fitted_loading", "-")):
            for side, colour in (("radius", "k"), ("ulna", "m")):
                a, y = patch_path(g[loading][()], names, side)
                ax.plot(a, y, style, color=colour, lw=1.5)
                ax.plot(a[-1], y[-1], "o", color=colour, ms=3)  # where the path ends (peak flexion)
        ax.set_ylim(0, 3.0 + np.pi / 2)
    fig.colorbar(im, ax=fig.axes[-1], label="h")
    fig.tight_layout()
    return fig


def profile_interval(e, name):
    if name == "alpha":  # a linear parameter
        lower, upper = e["alpha_lower95"], e["alpha_upper95"]
    else:
        lower, upper = 10 ** e[f"log10_{name}_lower95"], 10 ** e[f"log10_{name}_upper95"]
    below = "≤ " if e[f"{name}_open_below"] else ""
    above = " (open above: the profile stays below the threshold to the bound)" if e[f"{name}_open_above"] else ""
    return f"[{below}{number(lower)}, {number(upper)}]{above}"


def tables(f):
    e = f["estimates"].attrs
    estimates = [["k_b", number(e["kb_per_s"]), "1/s", profile_interval(e, "kb") if "kb" in f["profiles"] else "–"],
                 ["k_m", number(e["km_per_kPa_s"]), "1/(kPa s)", profile_interval(e, "km") if "km" in f["profiles"] else "–"],
                 ["S k_m/(1 + S k_b t_active)", number(e["combination_per_kPa_s"]), "1/(kPa s)",
                  profile_interval(e, "combination") if "combination" in f["profiles"] else "–"]]
    if e.get("alpha_free", 0):  # the GSK101 group's share of the mechanosensitivity
        estimates.append(["alpha = k_m(GSK101)/k_m", number(e["alpha"]), "1",
                          profile_interval(e, "alpha") if "alpha" in f["profiles"] else "–"])
    fit = [["chi2", number(e["chi2"])], ["degrees of freedom", str(e["degrees_of_freedom"])],
           ["p-value", number(e["p_value"], 3)], ["objective", text(f["inputs"].attrs["objective"])],
           ["fidelity", text(f["inputs"].attrs["fidelity"])],
           ["evaluations", f"{len(f['evaluations/chi2'])} ({int(f['evaluations/failed'][()].sum())} failed)"]]
    s = f["estimates"]
    terms = [[name, number(p), number(m), number(se), number(((p - m) / se) ** 2, 3)]
             for name, p, m, se in zip(text(e["terms"]).split(","), s["term_predicted"][()], s["term_measured"][()],
                                       s["term_se"][()])]
    cycles = [[name, number(c.attrs["kb_per_s"]), number(c.attrs["km_per_kPa_s"]), number(c.attrs["seconds"], 3),
               str(c.attrs["newton_iterations"]), "yes" if c.attrs["resumed_from_journal"] else "no"]
              for name, c in f["cycles"].items()]
    return [Table("estimates", "Estimates with their 95 % profile intervals", ["parameter", "value", "unit",
                                                                              "95 % interval"], estimates),
            Table("fit-quality", "Fit", ["", ""], fit),
            Table("chi2-terms", "Terms of chi2", ["term", "predicted", "measured", "SE", "chi2"], terms),
            Table("cycles", "Response cycles", ["cycle", "k_b [1/s]", "k_m [1/(kPa s)]", "time [s]",
                                                "Newton iterations", "from the journal"], cycles)]


def headline(f):
    """The fit's quality, and what a poor fit means where there is one: the χ² floor, which no
    parameter of the fit removes."""
    e = f["estimates"].attrs
    chi2, nu, p = float(e["chi2"]), int(e["degrees_of_freedom"]), float(e["p_value"])
    out = [chi2_quality(chi2, nu, p)]
    if nu > 0 and p < 0.05:
        floor = [line for line in lines(e.get("findings", "")) if line.startswith("chi2 floor")]
        out.append("A poor fit: at no parameter value do the predicted metrics meet the measured means within their "
                   "standard errors, so the data reject the model, not only these rates"
                   + (f" ({floor[0]})." if floor else "."))
        if floor and not e.get("alpha_free", 0) and float(e.get("alpha", 0)) == 0:
            out.append("With alpha fixed at 0 the GSK101 group grows by k_b alone, which swells the humerus nearly "
                       "uniformly and makes no lateral epicondyle; freeing alpha (compare) tests whether the treated "
                       "group keeps part of its mechanosensitivity.")
    return out


def warnings(f):
    found = lines(f["estimates"].attrs.get("findings", ""))
    return found + (lines(f["loading"].attrs.get("findings", "")) if "loading" in f else [])


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
