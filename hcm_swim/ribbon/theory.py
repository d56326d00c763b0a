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

Beside this reconstruction, ``authors_theory`` evaluates the paper's first author's own archived
method (zero twist at both ends of the half ribbon, P_cr from the first zero of J_{1/4}, a sin^2
energy balance, barrier 6 P_cr v_B for both halves); ``theory`` carries its results as the
``paper_*`` fields of ``TheoryResult``. docs/theory.md compares the two.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
from scipy import integrate, optimize, special

from hcm_swim.errors import RunError
from hcm_swim.ribbon.geometry import RibbonGeometry
from hcm_swim.ribbon.materials import Material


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


# ---------------------------------------------------------------------------------------------
# The authors' own method
# ---------------------------------------------------------------------------------------------

AUTHORS_BESSEL_ZERO = 2.78088772
"""First zero of J_{1/4} as the authors' code hard-codes it; ``bessel_j_quarter_first_zero`` computes it."""

AUTHORS_PETG = Material("petg_authors", young_pa=1738e6, density_kg_m3=1200.0, poisson=0.3)
"""The sheet the authors' code uses (PETG, E = 1738 MPa, nu = 0.3; rho = 1.2 g/cm^3 from the paper).
The project's own plastic (hcm_swim/ribbon/materials.py) has E = 1.73 GPa and nu = 0.35."""

_AUTHORS_QUADRATURE_NODES = 32  # Gauss-Legendre on the half ribbon; 16 nodes already agree to 1e-11


@functools.lru_cache(maxsize=1)
def bessel_j_quarter_first_zero() -> float:
    """z0, the first positive zero of the Bessel function J_{1/4} (2.7808877240)."""
    return optimize.brentq(lambda x: special.jv(0.25, x), 2.0, 3.5, xtol=1e-15, rtol=1e-15)


@functools.lru_cache(maxsize=1)
def _authors_unit_mode(nodes: int = _AUTHORS_QUADRATURE_NODES):
    """The authors' twist shape on the unit half ribbon, at Gauss-Legendre nodes.

    Returns (sigma, w, f, df, f_max) with sigma = (Le - z) / Le in (0, 1), w the weights on [0, 1],
    f = sqrt(sigma) J_{1/4}(z0 sigma^2) and df = df/dsigma = 2 z0 sigma^{3/2} J_{-3/4}(z0 sigma^2),
    so that phi(z) = A1 sqrt(Le) f and dphi/dz = -A1 df / sqrt(Le), and f_max = max f on [0, 1].
    Cached: ``design_map`` calls the theory many times.
    """
    z0 = bessel_j_quarter_first_zero()
    x, w = special.roots_legendre(nodes)
    sigma, w = 0.5 * (x + 1.0), 0.5 * w
    f = np.sqrt(sigma) * special.jv(0.25, z0 * sigma**2)
    df = 2.0 * z0 * sigma**1.5 * special.jv(-0.75, z0 * sigma**2)
    peak = optimize.minimize_scalar(lambda x: -math.sqrt(x) * special.jv(0.25, z0 * x * x),
                                    bounds=(0.0, 1.0), method="bounded", options={"xatol": 1e-10})
    return sigma, w, f, df, -float(peak.fun)


@dataclasses.dataclass(frozen=True)
class AuthorsTheory:
    """The authors' method evaluated for one ribbon (see ``authors_theory``); SI units.

    Attributes:
      bistable: closing angle > 0; if False every field but ``bessel_zero``, ``le_m`` and
        ``p_cr_n`` is 0.
      bessel_zero: z0, the first zero of J_{1/4} [-].
      le_m: Le = L1 (gamma_s + 1), the half ribbon [m].
      p_cr_n: P_cr = 2 z0 sqrt(E I_w G J) / Le^2 [N].
      travel_m: v_B = L1 gamma_s (theta + asin(1 / gamma_s)) [m].
      amplitude_a1: A1 of phi(z) = sqrt(Le - z) A1 J_{1/4}(b1/2 (Le - z)^2) [m^-1/2].
      twist_peak_deg: max over z of phi [deg].
      psi_l_slope_deg: du/dz(Le), a small-deflection slope in radians, quoted in degrees as the
        paper does ("the paper's slope") [deg].
      psi_l_atan_deg: atan(du/dz(Le)), the angle of the tip's tangent for that slope [deg].
      stored_energy_j: E_s = 2 P_cr v_B, both halves [J].
      max_energy_j: E_max = 4 E_s along the snap (the authors' unproven assumption) [J].
      u_barr_j: E_max - E_s = 6 P_cr v_B [J].
      u_barr_dimensionless: u_barr_j L1 / (E I_w) [-].
    """

    bistable: bool
    bessel_zero: float
    le_m: float
    p_cr_n: float
    travel_m: float
    amplitude_a1: float
    twist_peak_deg: float
    psi_l_slope_deg: float
    psi_l_atan_deg: float
    stored_energy_j: float
    max_energy_j: float
    u_barr_j: float
    u_barr_dimensionless: float

    def as_dict(self) -> dict[str, float | bool]:
        return dataclasses.asdict(self)


def authors_theory(geometry: RibbonGeometry, material: Material) -> AuthorsTheory:
    """psi_l and the energy barrier by the paper's first author's own method.

    Source: the public repository zechenxiong/BistableMechanism (MATLAB; ``shell.m`` section 17
    "calculate psi with gamma", and ``shellBarrEner.m``), restated in
    /work/shared/reference/authors-theory-code.md. Implemented from that restatement, in SI units:

      I_w = h t^3 / 12, J = h t^3 / 3, G = E / (2 (1 + nu)), Le = L1 (gamma_s + 1) (the half ribbon)
      P_cr = 2 z0 sqrt(E I_w G J) / Le^2, z0 = 2.78088772 the first zero of J_{1/4}
      v_B = L1 gamma_s (theta + asin(1 / gamma_s))        (= L2 alpha, the closing travel)
      phi(z) = sqrt(Le - z) A1 J_{1/4}(b1/2 (Le - z)^2),   b1 = 2 z0 / Le^2
      A1 from U(A1) = P_cr v_B,  U = P_cr^2 / (2 E I_w) int_0^Le sin^2(phi) (Le - z)^2 dz
                                     + G J / 2 int_0^Le (dphi/dz)^2 dz
      psi_l = du/dz(Le) = P_cr / (E I_w) int_0^Le phi (Le - z) dz       (rad; quoted in degrees)
      E_s = 2 P_cr v_B,  E_max = 4 E_s,  U_barr = E_max - E_s = 6 P_cr v_B,  U_barr L1 / (E I_w).

    Assumptions that are the authors' (not ours): each half is a straight ribbon of length Le with
    zero twist at both ends (z = 0, the core centre, and z = Le, the rivet), which is what makes
    P_cr the J_{1/4} zero (their file lists the encastre cantilever's 4.0126 as an alternative);
    the sin^2 energy balance; E_max = 4 E_s, which their own comment says is assumed, not proven;
    the thin-limit J; small deflections (the slope is not an angle). The authors used
    E = 1738 MPa and nu = 0.3 (``AUTHORS_PETG``); pass that material to reproduce their numbers
    (39.0 and 34.1 "deg" for the paper's two fish bodies).

    Numerics (ours): z0 by brentq on scipy.special.jv; the integrals by 32-point Gauss-Legendre
    (phi is analytic in z: sqrt(s) J_{1/4}(b s^2 / 2) = s times a series in s^4), with
    dphi/dz = -A1 b1 (Le - z)^{3/2} J_{-3/4}(b1/2 (Le - z)^2). U is strictly increasing in A1
    (dU/dA1 is proportional to int phi (Le - z)^2 [sin(2 phi) + 2 phi] / A1 >= 0, using
    G J int phi'^2 = P_cr^2 / (E I_w) int phi^2 (Le - z)^2 for the buckling mode), so the root
    is unique; it is bracketed between the linearised (phi^2) solution and the torsion-only bound
    and found by safeguarded Newton.
    """
    z0 = bessel_j_quarter_first_zero()
    h, t = geometry.width_m, geometry.thickness_m
    e, g = material.young_pa, material.shear_modulus_pa
    i_w, j = h * t**3 / 12.0, h * t**3 / 3.0
    ei, gj = e * i_w, g * j
    l1, gamma = geometry.core_half_length_m, geometry.gamma_s
    le = l1 * (gamma + 1.0)
    p_cr = 2.0 * z0 / le**2 * math.sqrt(ei * gj)
    v_b = l1 * gamma * (geometry.theta_rad + math.asin(1.0 / gamma))
    if v_b <= 0.0:
        return AuthorsTheory(False, z0, le, p_cr, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)

    sigma, w, f, df, f_max = _authors_unit_mode()
    s = le * sigma  # s = Le - z at the quadrature nodes [m]
    weights = le * w  # int_0^Le ... dz = sum(weights * ...)
    shape = math.sqrt(le) * f  # phi / A1 = sqrt(Le - z) J_{1/4}(b1/2 (Le - z)^2) [m^1/2]
    shape_dz = -df / math.sqrt(le)  # d(phi / A1)/dz [m^-1/2]

    bend = p_cr**2 / (2.0 * ei)
    weighted_s2 = weights * s**2
    torsion = 0.5 * gj * float(np.dot(weights, shape_dz**2))  # U_torsion / A1^2

    def residual(a1: float) -> tuple[float, float]:
        """U(A1) - P_cr v_B and dU/dA1."""
        phi = a1 * shape
        return (bend * float(np.dot(weighted_s2, np.sin(phi) ** 2)) + torsion * a1 * a1 - work,
                bend * float(np.dot(weighted_s2 * shape, np.sin(2.0 * phi))) + 2.0 * torsion * a1)

    # U is increasing; sin^2 <= phi^2 puts the root above the linearised amplitude, and the
    # torsion term alone below a_max. Newton inside that bracket, bisecting if a step leaves it.
    work = p_cr * v_b
    lo = math.sqrt(work / (bend * float(np.dot(weighted_s2, shape**2)) + torsion))
    hi = math.sqrt(work / torsion)
    a1 = lo
    for _ in range(100):
        value, slope_u = residual(a1)
        if value == 0.0:
            break
        if value < 0.0:
            lo = a1
        else:
            hi = a1
        step = a1 - value / slope_u if slope_u > 0.0 else 0.5 * (lo + hi)
        if not lo < step < hi:
            step = 0.5 * (lo + hi)
        if abs(step - a1) <= 1e-14 * a1:
            a1 = step
            break
        a1 = step
    else:
        raise RunError(f"authors_theory: no amplitude for {geometry}")
    phi = a1 * shape
    slope = p_cr / ei * float(np.dot(weights, phi * s))
    stored = 2.0 * p_cr * v_b
    u_barr = 4.0 * stored - stored
    return AuthorsTheory(
        bistable=True,
        bessel_zero=z0,
        le_m=le,
        p_cr_n=p_cr,
        travel_m=v_b,
        amplitude_a1=a1,
        twist_peak_deg=math.degrees(a1 * math.sqrt(le) * f_max),
        psi_l_slope_deg=math.degrees(slope),
        psi_l_atan_deg=math.degrees(math.atan(slope)),
        stored_energy_j=stored,
        max_energy_j=4.0 * stored,
        u_barr_j=u_barr,
        u_barr_dimensionless=u_barr * l1 / ei,
    )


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
    # Our psi_l_deg above is the small-deflection slope du/dz(l) quoted in degrees; this is atan of it.
    psi_l_atan_deg: float = 0.0
    # The authors' own method (``authors_theory``); 0 where not bistable, except the buckling load.
    paper_psi_l_slope_deg: float = 0.0  # the paper's slope du/dz(Le) [rad], quoted in degrees
    paper_psi_l_atan_deg: float = 0.0  # atan of that slope [deg]
    paper_p_cr_n: float = 0.0  # 2 z0 sqrt(E I G J) / Le^2, z0 the first zero of J_{1/4} [N]
    paper_u_barr_j: float = 0.0  # 6 P_cr v_B, both halves [J]
    paper_u_barr_dimensionless: float = 0.0  # paper_u_barr_j L1 / (E I_eta) [-]

    def as_dict(self) -> dict[str, float | bool]:
        return dataclasses.asdict(self)


def theory(geometry: RibbonGeometry, material: Material) -> TheoryResult:
    """Evaluates Eq. 1-3 for a ribbon, by our reconstruction and (the ``paper_*`` fields) by the
    authors' own method (``authors_theory``). A geometry with closing angle <= 0 is reported not
    bistable: its angles and energies are 0 (the buckling loads are still given)."""
    l = geometry.half_length_m
    h, t = geometry.width_m, geometry.thickness_m
    ei = material.young_pa * h * t**3 / 12.0
    gj = material.shear_modulus_pa * h * t**3 / 3.0  # thin-limit J, as the paper's invariance implies
    k_cr, zeta, phi = cantilever_ltb_mode()
    p_cr = k_cr * math.sqrt(ei * gj) / l**2
    alpha = geometry.closing_angle_rad
    t_star = geometry.total_length_m**2 / (t * material.wave_speed_m_s)
    authors = authors_theory(geometry, material)
    if alpha <= 0.0:
        return TheoryResult(math.degrees(alpha), False, ei, gj, p_cr, k_cr, 0.0, 0.0, 0.0, 0.0, 0.0,
                            t_star, paper_p_cr_n=authors.p_cr_n)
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
        psi_l_atan_deg=math.degrees(math.atan(psi_l)),
        paper_psi_l_slope_deg=authors.psi_l_slope_deg,
        paper_psi_l_atan_deg=authors.psi_l_atan_deg,
        paper_p_cr_n=authors.p_cr_n,
        paper_u_barr_j=authors.u_barr_j,
        paper_u_barr_dimensionless=authors.u_barr_dimensionless,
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
