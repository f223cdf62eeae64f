#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Independent values of the closed-form viscous indentation forces (docs/model.md (M48)-(M50)) for
tests/test_spherical_indentation.cc: the hereditary integral over h^{3/2} evaluated by adaptive
quadrature (scipy.integrate.quad, s = u^2 to remove the square root at contact), not by the
project's Gauss rule. Prints the force [nN] of each solid at each time."""
import math

from scipy.integrate import quad

R, V, h_hold = 25.0, 0.1, 5.0       # um, um/s, um: contact at t = 0, ramp to 50 s, then held
mu, lam, D = 100.0, 100.0, 5.0     # kPa, kPa, um^2/s
w, tau = 0.5, 10.0                 # one Prony term: G(t) = mu (1 + w e^(-t/tau))
nu = lam / (2 * (lam + mu))
r_inf = 1 / (2 * (1 - nu))
t_ramp = h_hold / V


def g(x):  # (M34)
    return 0.491 * math.exp(-0.908 * math.sqrt(x)) + 0.509 * math.exp(-1.679 * x)


def force(t, drains, relaxes):
    t_e = min(t, t_ramp)
    a2 = R * V * t_e

    def integrand(u):  # s = u^2: d(h^{3/2})/ds ds = 1.5 V^{3/2} sqrt(s) ds = 3 V^{3/2} u^2 du
        s = u * u
        P = r_inf + (1 - r_inf) * g(D * (t - s) / a2) if drains else r_inf
        G = 1 + w * math.exp(-(t - s) / tau) if relaxes else 1
        return P * G * 3 * V**1.5 * u * u

    value, _ = quad(integrand, 0, math.sqrt(t_e), epsabs=0, epsrel=1e-13, limit=500)
    return 16 / 3 * mu * math.sqrt(R) * value


for name, drains, relaxes in (("poroelastic", True, False), ("viscoelastic", False, True),
                              ("poroviscoelastic", True, True)):
    print(name, " ".join("%.12e" % force(t, drains, relaxes) for t in (20.0, 50.0, 120.0)))
