#!/usr/bin/python3
"""Figure of a permeability fit from its HDF5 result: each curve as recorded with its segments and
contact point, fitted vs measured curves with residuals, and the profile of the objective over
log10 K0 with its 95 % threshold.
Usage: permeability_fit.py RESULT.h5 FIGURE.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

SEGMENTS = (("approach", "0.85"), ("ramp", "tab:blue"), ("hold", "tab:green"), ("unloading", "tab:red"))


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def draw_recorded(ax, curves):
    """Every curve's recorded force against time; the first's segments shaded (the unloading cut)
    and its contact point in the title."""
    for c in curves:
        r = c["recorded"]
        ax.plot(r["time_s"][()], r["force_uN"][()], "-", lw=0.8, label=f"{text(c.attrs['name'])} as recorded")
    c = curves[0]
    for segment, colour in SEGMENTS:
        n = c.attrs[f"{segment}_samples"]
        if n > 0:
            label = segment + (" (cut)" if segment == "unloading" else "")
            ax.axvspan(c.attrs[f"{segment}_start_s"], c.attrs[f"{segment}_end_s"], color=colour, alpha=0.15, label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("force as recorded [uN]")
    method = text(c.attrs["contact_point_method"])
    depth = c.attrs["contact_point_recorded_depth_um"]
    title = f"{text(c.attrs['name'])}: contact point ({method}) at recorded depth {depth:.4g} um"
    if "contact_point_uncertainty95_um" in c.attrs:
        title += f" +- {c.attrs['contact_point_uncertainty95_um']:.2g}"
    ax.set_title(title, fontsize=8)
    ax.legend(fontsize=7)


def main(result, figure):
    with h5py.File(result, "r") as f:
        curves = [f["curves"][k] for k in sorted(f["curves"], key=int)]
        recorded = [c for c in curves if "recorded" in c]
        has_profile = "profile" in f
        n = 2 + has_profile + (1 if recorded else 0)
        fig, axes = plt.subplots(1, n, figsize=(5 * n, 4.2))
        if recorded:
            draw_recorded(axes[0], recorded)
            axes = axes[1:]
        for c in curves:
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
            p = f["profile"]
            x, rss, threshold = p["log10_K0_um2"][()], p["rss"][()], p.attrs["threshold"]
            pieces = p["confidence_set"][()].reshape(-1, 2)
            axes[2].semilogy(x, rss, "-o", ms=3)
            axes[2].axhline(threshold, color="r", lw=1, label="95 % threshold")
            for a, b in pieces:
                axes[2].axvspan(a, b, color="g", alpha=0.15)
            axes[2].set_xlabel("log10 K0 [um^2]")
            axes[2].set_ylabel("profile of the residual sum of squares")
            axes[2].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(figure, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
