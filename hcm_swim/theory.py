"""Closed-form HCM theory: the paper's Eq. 1-3, reconstructed (derivation in docs/theory.md).

Model ("kinked-to-straight" and small-deflection assumptions of the paper): each half of the
assembled clip is a straight cantilever of length l = L1 + L2, clamped at the core centre (the
symmetry point, z = 0) and loaded at the tip (z = l) by the rivet force P acting in the ribbon's
stiff plane. It buckles laterally-torsionally at

    P_cr = k_cr sqrt(E I_eta G J) / l^2,   k_cr = 4.0126 (Timoshenko & Gere, ch. 6),

with twist mode phi(z) solving G J phi'' + P^2 (l - z)^2 / (E I_eta) phi = 0, phi(0) = 0, phi'(l) = 0,
and lateral bending E I_eta u'' = -P (l - z) phi. The amplitude follows from closing the clip:
at the (flat) post-buckling plateau P = P_cr the tip must travel the arc L2 * alpha, alpha the
closing angle, along the load, and the second-order tip travel of the buckled cantilever is
Delta = (P / E I_eta) * integral (l - z)^2 phi^2 dz. Then Eq. 1 gives

    psi_l = -(P_cr / E I_eta) integral phi (l - z) dz.

The stored energy of one stable state is the work at constant P_cr, U_eq = P_cr L2 alpha, and the
barrier (Eq. 2) follows the paper's analogy with a pinned-pinned arch (second mode at 4 P_cr):
U_barr = 3 P_cr L2 alpha. The snap time scale is Eq. 3, t* = (2l)^2 / (t sqrt(E / rho_s)).

As in the paper, J = h t^3 / 3 (thin limit), so psi_l and U_barr L1 / (E I_eta) depend on
(theta, gamma_s) and Poisson's ratio only.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
from scipy import integrate, optimize

from hcm_swim.geometry import RibbonGeometry
from hcm_swim.materials import Material


@functools.lru_cache(maxsize=1)
def cantilever_ltb_mode(samples: int = 4001) -> tuple[float, np.ndarray, np.ndarray]:
    """Lateral-torsional buckling of a tip-loaded cantilever, non-dimensional.

    Solves phi'' + k^2 (1 - zeta)^2 phi = 0 on zeta in [0, 1] with phi(0) = 0, phi'(1) = 0 and returns
    (k_cr, zeta, phi) with k_cr = P_cr l^2 / sqrt(E I G J) and phi normalised to max |phi| = 1.
    """

    def shoot(k: float):
        return integrate.solve_ivp(
            lambda z, y: [y[1], -k * k * (1.0 - z) ** 2 * y[0]], (0.0, 1.0), [0.0, 1.0],
            rtol=1e-11, atol=1e-13, dense_output=True)

    k_cr = optimize.brentq(lambda k: shoot(k).y[1, -1], 3.0, 5.0, xtol=1e-12)
    zeta = np.linspace(0.0, 1.0, samples)
    phi = shoot(k_cr).sol(zeta)[0]
    return k_cr, zeta, phi / np.max(np.abs(phi))


@dataclasses.dataclass(frozen=True)
class TheoryResult:
    """Closed-form predictions for one ribbon; SI units, angles in degrees where named so."""

    closing_angle_deg: float
    bistable: bool
    weak_bending_stiffness_n_m2: float
    torsional_stiffness_n_m2: float
    p_cr_n: float
    k_cr: float
    psi_l_deg: float
    twist_amplitude_deg: float
    u_eq_j: float
    u_barr_j: float
    u_barr_dimensionless: float
    snap_time_scale_s: float

    def as_dict(self) -> dict[str, float | bool]:
        return dataclasses.asdict(self)


def theory(geometry: RibbonGeometry, material: Material) -> TheoryResult:
    """Evaluates Eq. 1-3 for a ribbon. A geometry with closing angle <= 0 is reported not bistable."""
    l = geometry.half_length_m
    h, t = geometry.width_m, geometry.thickness_m
    ei = material.young_pa * h * t**3 / 12.0
    gj = material.shear_modulus_pa * h * t**3 / 3.0  # thin-limit J, as the paper's invariance implies
    k_cr, zeta, phi = cantilever_ltb_mode()
    p_cr = k_cr * math.sqrt(ei * gj) / l**2
    alpha = geometry.closing_angle_rad
    t_star = geometry.total_length_m**2 / (t * material.wave_speed_m_s)
    if alpha <= 0.0:
        return TheoryResult(math.degrees(alpha), False, ei, gj, p_cr, k_cr, 0.0, 0.0, 0.0, 0.0, 0.0,
                            t_star)
    # Mode integrals over zeta = z / l (dimensionless).
    i1 = integrate.trapezoid((1.0 - zeta) * phi, zeta)
    i2 = integrate.trapezoid((1.0 - zeta) ** 2 * phi**2, zeta)
    kappa = p_cr / ei  # [1/m^2]
    travel = geometry.arm_length_m * alpha  # tip travel along the load while closing [m]
    amplitude = math.sqrt(travel / (kappa * l**3 * i2))  # peak twist [rad]
    psi_l = kappa * l**2 * amplitude * i1
    u_eq = p_cr * travel
    u_barr = 3.0 * u_eq
    return TheoryResult(
        closing_angle_deg=math.degrees(alpha),
        bistable=True,
        weak_bending_stiffness_n_m2=ei,
        torsional_stiffness_n_m2=gj,
        p_cr_n=p_cr,
        k_cr=k_cr,
        psi_l_deg=math.degrees(psi_l),
        twist_amplitude_deg=math.degrees(amplitude),
        u_eq_j=u_eq,
        u_barr_j=u_barr,
        u_barr_dimensionless=u_barr * geometry.core_half_length_m / ei,
        snap_time_scale_s=t_star,
    )


@dataclasses.dataclass(frozen=True)
class DesignMap:
    """psi_l [deg] and dimensionless barrier over a (theta, gamma_s) grid (paper Fig. 2C/F)."""

    theta_deg: np.ndarray
    gamma_s: np.ndarray
    psi_l_deg: np.ndarray  # shape (len(gamma_s), len(theta_deg)); 0 where not bistable
    u_barr_dimensionless: np.ndarray


def design_map(theta_deg: np.ndarray, gamma_s: np.ndarray, material: Material) -> DesignMap:
    """Evaluates the theory over a grid of shape factors; E, L1, h, t do not matter (any positive
    values give the same map), only Poisson's ratio of ``material`` does."""
    theta_deg, gamma_s = np.asarray(theta_deg, float), np.asarray(gamma_s, float)
    psi = np.zeros((gamma_s.size, theta_deg.size))
    ubar = np.zeros_like(psi)
    for i, g in enumerate(gamma_s):
        for j, th in enumerate(theta_deg):
            geometry = RibbonGeometry(float(th), float(g), 0.175, 0.015, 0.000381)
            result = theory(geometry, material)
            psi[i, j], ubar[i, j] = result.psi_l_deg, result.u_barr_dimensionless
    return DesignMap(theta_deg, gamma_s, psi, ubar)
