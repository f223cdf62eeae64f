#!/usr/bin/python3
"""The report of `jointcal fit-growth`: the figure (the chi2 map over (k_b, k_m) with every
evaluation, the profiles of chi2 along each parameter, predicted against measured metrics, the
predicted surface maps at the estimate beside the measured mean maps when the fit was given them),
the estimates with their profile intervals, the chi2 terms and what the data determine.
Usage: growth_fit.py RESULT.h5 OUT.png"""
import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, lines, number, text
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
    for name, label in (("kb", "k_b [1/s]"), ("km", "k_m [1/(kPa s)]")):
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
    return [("The chi2 map, the profiles, the metrics and the surface maps at the estimate", fig)]


def profile_interval(e, name):
    lower, upper = 10 ** e[f"log10_{name}_lower95"], 10 ** e[f"log10_{name}_upper95"]
    below = "≤ " if e[f"{name}_open_below"] else ""
    above = " (open above: the profile stays below the threshold to the bound)" if e[f"{name}_open_above"] else ""
    return f"[{below}{number(lower)}, {number(upper)}]{above}"


def tables(f):
    e = f["estimates"].attrs
    estimates = [["k_b", number(e["kb_per_s"]), "1/s", profile_interval(e, "kb") if "kb" in f["profiles"] else "–"],
                 ["k_m", number(e["km_per_kPa_s"]), "1/(kPa s)", profile_interval(e, "km") if "km" in f["profiles"] else "–"],
                 ["S k_m/(1 + S k_b t_active)", number(e["combination_per_kPa_s"]), "1/(kPa s)",
                  f"[{number(e['combination_lower_per_kPa_s'])}, {number(e['combination_upper_per_kPa_s'])}]"]]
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


def warnings(f):
    return lines(f["estimates"].attrs.get("findings", ""))


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
