#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of a permeability fit (`jointcal fit-permeability`) from its HDF5 result: the
figure (each curve as recorded with its segments and contact point, fitted vs measured curves with
residuals, the profile of the objective over log10 K0 with its 95 % threshold), the estimates and
the fit's warnings.
Usage: permeability_fit.py RESULT.h5 FIGURE.png"""
import matplotlib.pyplot as plt

import figure_file
from report_parts import Table, interval, lines, number, text

RESULT_TYPE = "fit-permeability"
SEGMENTS = (("preconditioning", "tab:purple"), ("approach", "0.85"), ("ramp", "tab:blue"), ("hold", "tab:green"),
            ("unloading", "tab:red"))
CUT = ("preconditioning", "unloading")


def recognises(f):
    return "curves" in f and "estimates" in f and "profile" in f or "iterations" in f and "curves" in f


def curves(f):
    return [f["curves"][k] for k in sorted(f["curves"], key=int)]


def draw_recorded(ax, recorded):
    """Every curve's recorded force against time; the first's segments shaded (the preconditioning and unloading cut)
    and its contact point in the title."""
    for c in recorded:
        r = c["recorded"]
        ax.plot(r["time_s"][()], r["force_uN"][()], "-", lw=0.8, label=f"{text(c.attrs['name'])} as recorded")
    c = recorded[0]
    for segment, colour in SEGMENTS:
        if c.attrs.get(f"{segment}_samples", 0) > 0:  # files before 0.1 hold no preconditioning
            label = segment + (" (cut)" if segment in CUT else "")
            ax.axvspan(c.attrs[f"{segment}_start_s"], c.attrs[f"{segment}_end_s"], color=colour, alpha=0.15, label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("force as recorded [uN]")
    method = text(c.attrs["contact_point_method"])
    depth = c.attrs["contact_point_recorded_depth_um"]
    name = text(c.attrs["name"]).rsplit("/", 1)[-1]  # a file's path as its name: the file alone
    title = f"{name}\ncontact point ({method}) at recorded depth {depth:.4g} um"
    if "contact_point_uncertainty95_um" in c.attrs:
        title += f" +- {c.attrs['contact_point_uncertainty95_um']:.2g}"
    if "contact_point_fitted_recorded_depth_um" in c.attrs:  # --fit-contact
        title += (f", fitted {c.attrs['contact_point_fitted_recorded_depth_um']:.4g}"
                  f" +- {c.attrs['contact_point_fitted_half_width95_um']:.2g}")
    ax.set_title(title, fontsize=8)
    ax.legend(fontsize=7)


def draw_profile(ax, p):
    x, rss, threshold = p["log10_K0_um2"][()], p["rss"][()], p.attrs["threshold"]
    ax.semilogy(x, rss, "-o", ms=3)
    ax.axhline(threshold, color="r", lw=1, label="95 % threshold")
    for a, b in p["confidence_set"][()].reshape(-1, 2):
        ax.axvspan(a, b, color="g", alpha=0.15)
    ax.set_xlabel("log10 K0 [um^2]")
    ax.set_ylabel("profile of the residual sum of squares")
    ax.legend(fontsize=7)


def figures(f):
    fitted = curves(f)
    recorded = [c for c in fitted if "recorded" in c]
    has_profile = "profile" in f
    n = 2 + has_profile + (1 if recorded else 0)
    fig, axes = plt.subplots(1, n, figsize=(5 * n, 4.2))
    if recorded:
        draw_recorded(axes[0], recorded)
        axes = axes[1:]
    for c in fitted:
        name = text(c.attrs["name"])
        t, data, model = c["time_s"][()], c["data"][()], c["model"][()]
        axes[0].plot(t, data, ".", ms=2, alpha=0.5, label=f"{name} measured")
        axes[0].plot(t, model, "-", lw=1.5, label=f"{name} fitted")
        axes[1].plot(t, 100 * (model - data), ".", ms=2, label=name)
    axes[0].set_xlabel("time [s]")
    axes[0].set_ylabel("force / measured peak force")
    axes[0].legend(fontsize=7)
    axes[1].axhline(0, color="k", lw=0.8)
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("residual, model - data [% of peak]")
    if has_profile:
        draw_profile(axes[2], f["profile"])
    fig.tight_layout()
    return [("Fitted and measured curves, residuals and the profile over log10 K0", fig)]


def headline(f):
    """The permeability with its interval and the residual's size."""
    e = f["estimates"]
    out = []
    if "K0" in e:
        a = e["K0"].attrs
        out.append(f"K0 = {number(a['value'])} {text(a['unit'])}, 95 % interval {estimate_interval(a)}")
    out.append(f"RMS residual {number(100 * e.attrs['rms_residual'], 3)} % of the peak force")
    return out


def estimate_interval(a):
    """An estimate's 95 % interval, or that the data do not determine it."""
    return interval(a["lower95"], a["upper95"]) if bool(a.get("determined", 1)) else "not determined by these data"


def tables(f):
    e = f["estimates"]
    rows = []
    for name, g in e.items():
        if not hasattr(g, "attrs") or "value" not in g.attrs:
            continue
        a = g.attrs
        widened = interval(a["lower95_with_model_accuracy"], a["upper95_with_model_accuracy"]) \
            if "lower95_with_model_accuracy" in a else "–"
        rows.append([name.replace("|", "/"), number(a["value"]), text(a["unit"]),
                     estimate_interval(a),
                     text(a["interval"]), widened])
    quality = [["converged", "yes" if e.attrs["converged"] else "NO"], ["termination", text(e.attrs["termination"])],
               ["RMS residual [% of the peak]", number(100 * e.attrs["rms_residual"], 3)],
               ["rank of the Jacobian", str(e.attrs["rank"])],
               ["assumed fluid viscosity [kPa s]", number(e.attrs["fluid_viscosity_kPa_s"])]]
    if "profile" in f:
        quality.append(["profile of log10 K0", text(f["profile"].attrs["shape"])])
    curve_rows = []
    for c in curves(f):
        a = c.attrs
        contact = number(a["contact_point_recorded_depth_um"])
        if "contact_point_uncertainty95_um" in a:
            contact += f" ± {number(a['contact_point_uncertainty95_um'], 2)}"
        curve_rows.append([text(a["name"]), text(a.get("format", "")), number(100 * a["hold_relaxation"], 3),
                           f"{text(a['contact_point_method'])}: {contact}",
                           f"{number(a.get('baseline_uN', 0))} ({text(a.get('baseline_source', ''))})",
                           "\n".join(lines(a.get("notes", "")))])
    return [Table("estimates", "Estimates with their 95 % intervals",
                  ["parameter", "value", "unit", "95 % interval", "from", "with the model's accuracy"], rows),
            Table("fit-quality", "Fit", ["", ""], quality),
            Table("curves", "Curves", ["curve", "format", "hold relaxation [%]", "contact point [um]",
                                       "baseline subtracted [uN]", "preparation"], curve_rows)]


def warnings(f):
    return lines(f["estimates"].attrs.get("warnings", ""))


if __name__ == "__main__":
    figure_file.main(figures, __doc__)
