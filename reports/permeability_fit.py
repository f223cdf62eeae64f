#!/usr/bin/python3
"""Figure of a permeability fit from its HDF5 result: fitted vs measured curves with residuals,
and the profile of the objective over log10 K0 with its 95 % threshold.
Usage: permeability_fit.py RESULT.h5 FIGURE.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(result, figure):
    with h5py.File(result, "r") as f:
        curves = [f["curves"][k] for k in sorted(f["curves"], key=int)]
        has_profile = "profile" in f
        fig, axes = plt.subplots(1, 3 if has_profile else 2, figsize=(15 if has_profile else 10, 4.2))
        for c in curves:
            name = c.attrs["name"]
            name = name.decode() if isinstance(name, bytes) else name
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
