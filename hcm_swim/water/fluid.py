"""Quasi-steady fluid forces on the ribbon, the fin and the head (strip theory), applied to MuJoCo.

MuJoCo's own fluid models act per body and cannot see a ribbon, so the water acts here on
*panels*: small pieces of surface, each with a point, a unit face normal and its own coefficients.

* ribbon panels: one per rod vertex, with the tributary length of half the adjacent edges; their
  normal is the head's lateral axis made perpendicular to the local rod tangent (the section's
  twist about the tangent is neglected, docs/swimming.md);
* rigid panels: strips of the fin and of the head, fixed in their body's frame.

Each panel carries, per step (all SI):

* normal pressure drag   F = -1/2 rho C_D A |v_n| v_n n              (Hoerner 1965)
* skin friction          F = -1/2 rho C_f A_wet |v_t| v_t,  C_f = 1.328 / sqrt(Re_L)   (Blasius,
  laminar: Re_L = |v_t| L / nu is 1e3-4e4 here, far below transition at ~5e5)
* added mass along n     m_a = rho pi s^2 / 4 per unit length for a strip of span s (potential
  flow; Lighthill 1960). The inertial part -m_a (n . J qacc) n is put into the mass matrix,
  M += m_a J_n^T J_n, between ``mj_step1`` and ``mj_step2`` (the discrete integrator reads the
  modified, refactored M: measured in tests/test_fluid.py), so that it is implicit: as an explicit
  force from the last step's acceleration an added mass 25x the ribbon's own mass is unstable. The
  rate-of-normal part of d/dt(m_a v_n n), -m_a ((dn/dt . v) n + v_n dn/dt), is applied as a force.
  Rigid panels (fin, head) also get the velocity-product part of the point's acceleration,
  -m_a (n . dJ/dt qvel) n, and the Munk couple -m_a v_n (v x n) on their body: with both, the power
  of the added-mass forces is exactly -d/dt (1/2 m_a v_n^2) (Kirchhoff's equations of a body in
  potential flow; Lamb, Hydrodynamics, 1932, Sec. 124-126; tested in tests/test_fluid.py). Without
  them the rate-of-normal force pumped energy into the rivet's light roll about the fin chord and
  the servo fish diverged at 0.25 ms (tethered) and 0.125 ms (free) (found by a helper's energy audit). Left out for the
  ribbon panels, whose normal is not a body's: their -m_a (n . dJ/dt qvel) n (~2e-3 N summed on
  the HCM fish, against ~3e-2 N of drag).
* buoyancy               F = rho g V (up); the weight is MuJoCo's gravity on the body masses.
* trailing edge          F = m w u n - 1/2 m w^2 tau at the fin's trailing edge (m the added mass
  per unit length there, tau the unit tangent towards the edge, n the normal, u and w the edge's
  velocity along tau and n): the momentum the body sheds into its wake, the boundary term of
  Lighthill's large-amplitude elongated-body theory (Lighthill, Proc. R. Soc. B 179, 125, 1971;
  Candelier, Boyer & Leroyer, J. Fluid Mech. 674, 196, 2011). Without it the added-mass forces,
  d/dt of a periodic momentum, give no mean thrust, and only the drag terms can push the fish.
  Reactive (Lighthill) plus resistive (drag) forces is the model of Porez, Boyer & Ijspeert
  (Int. J. Robot. Res. 33, 1322, 2014).

Every term can be switched off (``FluidTerms``), for tests and for scenes in air.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from hcm_swim.errors import InputError


@dataclasses.dataclass(frozen=True)
class Water:
    """The fluid's properties.

    Attributes:
      density_kg_m3: rho (fresh water at 20 C: 998).
      kinematic_viscosity_m2_s: nu (fresh water at 20 C: 1.0e-6).
    """

    density_kg_m3: float = 998.0
    kinematic_viscosity_m2_s: float = 1.0e-6

    def __post_init__(self) -> None:
        if not self.density_kg_m3 > 0:
            raise InputError(f"water.density_kg_m3 must be > 0, got {self.density_kg_m3}")
        if not self.kinematic_viscosity_m2_s > 0:
            raise InputError(f"water.kinematic_viscosity_m2_s must be > 0, got {self.kinematic_viscosity_m2_s}")


@dataclasses.dataclass(frozen=True)
class FluidTerms:
    """Which force terms act (all on by default). ``kirchhoff`` (with ``added_mass``): the rigid
    panels' velocity-product acceleration and Munk couple that make the added mass
    energy-consistent (off reproduces the model before 2026-12-13, which diverged at small dt)."""

    drag: bool = True
    friction: bool = True
    added_mass: bool = True
    buoyancy: bool = True
    trailing_edge: bool = True
    kirchhoff: bool = True


@dataclasses.dataclass(frozen=True)
class TrailingEdge:
    """Where the body sheds its wake: a point, tangent and normal fixed in ``body``'s frame, and the
    added mass per unit length m there [kg/m]."""

    body: int
    local_point: np.ndarray
    local_tangent: np.ndarray
    local_normal: np.ndarray
    added_mass_per_length_kg_m: float


# Laminar flat-plate skin friction, mean over a plate of length L (Blasius): C_f = 1.328 / sqrt(Re_L).
BLASIUS_COEFFICIENT = 1.328


@dataclasses.dataclass
class PanelSet:
    """Panels as arrays (K panels). Rigid panels give ``local_point``/``local_normal`` in their
    body's frame; ribbon panels (``vertex`` >= 0) take point and normal from the rod each step.

    Attributes:
      body: MuJoCo body id each panel moves with.
      vertex: flex vertex id (ribbon panels) or -1 (rigid panels).
      neighbours: (K, 2) flex vertex ids whose difference is the local tangent (ribbon panels).
      local_point, local_normal: (K, 3) in the body frame (rigid panels) [m], [-].
      drag_area_m2: C_D times the face area, one side [m^2].
      wetted_area_m2: area that skin friction acts on, both sides [m^2].
      friction_length_m: length L of the Reynolds number Re_L [m].
      added_mass_kg: added mass along the normal [kg].
      volume_m3: displaced volume (buoyancy) [m^3].
      part: a label per panel ("ribbon", "fin", "head") for reports.
    """

    body: np.ndarray
    vertex: np.ndarray
    neighbours: np.ndarray
    local_point: np.ndarray
    local_normal: np.ndarray
    drag_area_m2: np.ndarray
    wetted_area_m2: np.ndarray
    friction_length_m: np.ndarray
    added_mass_kg: np.ndarray
    volume_m3: np.ndarray
    part: np.ndarray

    @staticmethod
    def concatenate(sets: list["PanelSet"]) -> "PanelSet":
        fields = [f.name for f in dataclasses.fields(PanelSet)]
        return PanelSet(**{f: np.concatenate([getattr(s, f) for s in sets]) for f in fields})

    def __len__(self) -> int:
        return len(self.body)


def rigid_panels(body: int, points: np.ndarray, normals: np.ndarray, drag_area_m2, wetted_area_m2,
                 friction_length_m, added_mass_kg, volume_m3, part: str) -> PanelSet:
    """Panels fixed in ``body``'s frame (fin strips, head strips)."""
    k = len(points)
    full = lambda v: np.broadcast_to(np.asarray(v, dtype=float), (k,)).copy()  # noqa: E731
    normals = np.asarray(normals, dtype=float).reshape(k, 3)
    return PanelSet(np.full(k, body), np.full(k, -1), np.full((k, 2), -1), np.asarray(points, float).reshape(k, 3),
                    normals / np.linalg.norm(normals, axis=1, keepdims=True), full(drag_area_m2),
                    full(wetted_area_m2), full(friction_length_m), full(added_mass_kg), full(volume_m3),
                    np.array([part] * k))


def ribbon_panels(model: mujoco.MjModel, flex_name: str, polyline: np.ndarray, width_m: float,
                  thickness_m: float, drag_coefficient: float, friction_length_m: float,
                  water: Water) -> PanelSet:
    """One panel per vertex of a rod flex, with the tributary length of half its adjacent edges
    (measured on the stress-free ``polyline``; the rod edges are inextensible)."""
    f = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_FLEX, flex_name)
    adr, num = model.flex_vertadr[f], model.flex_vertnum[f]
    edges = np.linalg.norm(np.diff(polyline, axis=0), axis=1)
    tributary = 0.5 * (np.r_[0.0, edges] + np.r_[edges, 0.0])
    idx = np.arange(num)
    neighbours = np.column_stack([np.maximum(idx - 1, 0), np.minimum(idx + 1, num - 1)]) + adr
    area = width_m * tributary
    return PanelSet(
        body=model.flex_vertbodyid[adr + idx].copy(), vertex=adr + idx, neighbours=neighbours,
        local_point=np.zeros((num, 3)), local_normal=np.zeros((num, 3)),
        drag_area_m2=drag_coefficient * area, wetted_area_m2=2.0 * area,
        friction_length_m=np.full(num, float(friction_length_m)),
        added_mass_kg=strip_added_mass_kg(water, width_m, tributary),
        volume_m3=area * thickness_m, part=np.array(["ribbon"] * num))


def strip_added_mass_kg(water: Water, span_m: float, length_m) -> np.ndarray:
    """rho pi s^2 / 4 times the strip length: a strip of span s moving normal to its face [kg]."""
    return water.density_kg_m3 * np.pi * span_m**2 / 4.0 * np.asarray(length_m, dtype=float)


_NEXT, _PREV = np.array([1, 2, 0]), np.array([2, 0, 1])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b over the last axis (broadcasting); np.cross's axis handling costs more than the
    arithmetic for these small arrays (a third of the fluid model's time, profiled)."""
    return a[..., _NEXT] * b[..., _PREV] - a[..., _PREV] * b[..., _NEXT]


def _skew(w: np.ndarray) -> np.ndarray:
    """The matrix S(w) with S(w) r = w x r."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _norm(x: np.ndarray) -> np.ndarray:
    """Euclidean norm over the last axis, keeping it (K, 1)."""
    return np.sqrt(np.einsum("ki,ki->k", x, x))[:, None]


def _angular_velocities(model: mujoco.MjModel, data: mujoco.MjData, bodies: np.ndarray) -> np.ndarray:
    """World angular velocity of each body [rad/s] (mjData.cvel holds it in its first three)."""
    return data.cvel[bodies, :3].copy()


def _dof_chains(model: mujoco.MjModel, bodies: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """For each body: the DOFs that move it (its own and its ancestors'), padded with the dummy
    index nv to a common length C, and for every pair (a, b) of them the index of entry
    (max, min) in MuJoCo's CSR mass matrix ``mjData.M`` (lower triangle; a dummy index one past
its end for upper-triangle
    and padding pairs, so that a symmetric outer product is added once). Also the bodies whose
    DOFs MuJoCo stores as decoupled ("simple" bodies: slides on a child of the world, whose mass
    matrix block is diagonal), where an added mass along a normal that no slide is aligned with
    cannot be represented."""
    chains = []
    for b in bodies:
        body = int(b)
        while body > 0 and model.body_dofnum[body] == 0:
            body = int(model.body_parentid[body])
        chain = []
        dof = int(model.body_dofadr[body] + model.body_dofnum[body] - 1) if body > 0 else -1
        while dof >= 0:
            chain.append(dof)
            dof = int(model.dof_parentid[dof])
        chains.append(chain)
    width = max((len(c) for c in chains), default=0)
    nv = model.nv
    padded = np.array([c + [nv] * (width - len(c)) for c in chains], dtype=int).reshape(len(chains), width)
    n_entries = int(model.M_rowadr[-1] + model.M_rownnz[-1]) if nv else 0  # len(mjData.M)
    # (row, column) -> entry of the CSR matrix; -1 where MuJoCo stores no entry, n_entries for
    # the padding row and column (index nv).
    lookup = np.full((nv + 1, nv + 1), -1, dtype=int)
    lookup[nv, :] = lookup[:, nv] = n_entries
    rows = np.repeat(np.arange(nv), model.M_rownnz)
    lookup[rows, model.M_colind[:n_entries]] = np.arange(n_entries)
    da, db = padded[:, :, None], padded[:, None, :]
    index = np.where(da >= db, lookup[np.maximum(da, db), np.minimum(da, db)], n_entries)
    missing = sorted({int(bodies[k]) for k in np.flatnonzero((index < 0).any(axis=(1, 2)))})
    index[index < 0] = n_entries
    return padded, index, missing


# Added mass of a rectangular plate a x b (a <= b) moving normal to itself, K rho pi a^2 b / 4, as a
# fraction K of the strip-theory value (Blevins, Formulas for Natural Frequency and Mode Shape,
# 1979, Table 14-2; the same values in Brennen, A Review of Added Mass and Fluid Inertial Forces,
# 1982): b/a -> K.
_PLATE_ASPECT = np.array([1.0, 1.25, 1.59, 2.0, 2.5, 3.0, 4.0, 5.0, 6.25, 8.0, 10.0])
_PLATE_FACTOR = np.array([0.579, 0.642, 0.704, 0.757, 0.801, 0.830, 0.871, 0.897, 0.918, 0.937, 0.952])


def plate_added_mass_factor(aspect_ratio: float) -> float:
    """K(b/a) of the table above (linear in between; 1 for a strip beyond b/a = 10 as 1/(b/a) -> 0)."""
    if aspect_ratio < 1.0:
        raise InputError(f"aspect ratio must be >= 1 (long side / short side), got {aspect_ratio}")
    if aspect_ratio <= _PLATE_ASPECT[-1]:
        return float(np.interp(aspect_ratio, _PLATE_ASPECT, _PLATE_FACTOR))
    # Beyond the table: interpolate in 1/(b/a) towards the strip limit K = 1 at b/a = infinity.
    s = 1.0 / aspect_ratio
    return float(1.0 - (1.0 - _PLATE_FACTOR[-1]) * s / (1.0 / _PLATE_ASPECT[-1]))


@dataclasses.dataclass
class FluidForces:
    """What the last ``apply`` computed, per panel (world frame) [N], for reports and tests."""

    drag: np.ndarray
    friction: np.ndarray
    added_mass_momentum: np.ndarray
    buoyancy: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    velocities: np.ndarray
    trailing_edge: np.ndarray  # (3,) force at the trailing edge [N]

    @property
    def total(self) -> np.ndarray:
        """Per-panel forces (the trailing-edge force is separate) [N]."""
        return self.drag + self.friction + self.added_mass_momentum + self.buoyancy


class FluidModel:
    """Applies the panels' forces to a model each step (call ``apply`` between mj_step1 and mj_step2).

    ``lateral_body`` is the body whose y axis the ribbon's rest normal follows (the head).
    """

    def __init__(self, model: mujoco.MjModel, panels: PanelSet, water: Water = Water(),
                 terms: FluidTerms = FluidTerms(), lateral_body: int = 0,
                 trailing_edge: TrailingEdge | None = None, allow_decoupled_dofs: bool = False):
        self.model, self.panels, self.water, self.terms = model, panels, water, terms
        self.trailing_edge = trailing_edge
        self._jac_te = np.zeros((3, model.nv))
        self.lateral_body = lateral_body
        k = len(panels)
        self._jac = np.zeros((k, 3, model.nv))
        # Ribbon panels' neighbours as panel indices (their velocities give the tangent's rate).
        panel_of_vertex = {int(v): k for k, v in enumerate(panels.vertex) if v >= 0}
        ribbon = panels.vertex >= 0
        self._neighbour_panels = np.array([[panel_of_vertex.get(int(v), -1) for v in pair]
                                           for pair in panels.neighbours[ribbon]], dtype=int).reshape(-1, 2)
        if (self._neighbour_panels < 0).any():
            raise ValueError("every ribbon panel's neighbour vertices must be panels too")
        self._chains, self._m_index, decoupled = _dof_chains(model, panels.body)
        # Joint of each chain DOF (index njnt for padding) and whether it is a hinge; None when a
        # chain holds a ball or free joint (then mj_jac computes the Jacobians).
        dof_joint = np.r_[model.dof_jntid, model.njnt]
        self._chain_joints = dof_joint[self._chains]
        types = np.r_[model.jnt_type, mujoco.mjtJoint.mjJNT_SLIDE][self._chain_joints]
        simple = np.isin(types, (mujoco.mjtJoint.mjJNT_SLIDE, mujoco.mjtJoint.mjJNT_HINGE)).all()
        self._hinge = (types == mujoco.mjtJoint.mjJNT_HINGE) if simple else None
        self._axes, self._anchors = np.zeros((model.njnt + 1, 3)), np.zeros((model.njnt + 1, 3))
        self._qvel = np.zeros(model.nv + 1)  # qvel with a zero for the padding index
        # Rigid panels with added mass, grouped by body (Kirchhoff's terms, one mj_jacDot per body).
        rigid = np.flatnonzero((panels.vertex < 0) & (panels.added_mass_kg > 0))
        self._rigid_groups = [(int(b), rigid[panels.body[rigid] == b]) for b in np.unique(panels.body[rigid])]
        self._jacp, self._jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
        self._munk_generalized = np.zeros(model.nv)
        if decoupled and terms.added_mass and not allow_decoupled_dofs:
            names = ", ".join(model.body(b).name or str(b) for b in decoupled[:3])
            raise ValueError(
                f"added mass needs the DOFs of body {names} coupled in MuJoCo's mass matrix, but "
                "MuJoCo stores them decoupled (slides on a child of the world): mount the bodies "
                "under a moving parent, or pass allow_decoupled_dofs=True to drop the couplings "
                "between their slides (exact only for normals along a slide axis)")
        self.gravity = model.opt.gravity.copy()
        self.last: FluidForces | None = None

    def points_and_normals(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """World points [m] and unit face normals of all panels."""
        p = self.panels
        rigid = p.vertex < 0
        points = np.empty((len(p), 3))
        normals = np.empty((len(p), 3))
        xmat = data.xmat[p.body[rigid]].reshape(-1, 3, 3)
        points[rigid] = data.xpos[p.body[rigid]] + np.einsum("kij,kj->ki", xmat, p.local_point[rigid])
        normals[rigid] = np.einsum("kij,kj->ki", xmat, p.local_normal[rigid])
        ribbon = ~rigid
        if ribbon.any():
            x = data.flexvert_xpos
            points[ribbon] = x[p.vertex[ribbon]]
            tangent = x[p.neighbours[ribbon, 1]] - x[p.neighbours[ribbon, 0]]
            tangent /= _norm(tangent)
            lateral = data.xmat[self.lateral_body].reshape(3, 3)[:, 1]
            n = lateral[None, :] - (tangent @ lateral)[:, None] * tangent
            normals[ribbon] = n / _norm(n)
        return points, normals

    def forces(self, data: mujoco.MjData) -> FluidForces:
        """The panels' forces at ``data``'s state, without applying them (for reports and
        observers when the water is stepped by the C plugin); ``data`` is left as it was."""
        return self.apply(data, write=False)

    def apply(self, data: mujoco.MjData, write: bool = True) -> FluidForces:
        """Writes the fluid forces into ``data.qfrc_applied`` and the added mass into ``data.M``.

        Must run after ``mj_step1`` (positions, velocities and M of this step) and before
        ``mj_step2``. ``write=False`` only computes them.
        """
        m, p, terms = self.model, self.panels, self.terms
        rho, nu = self.water.density_kg_m3, self.water.kinematic_viscosity_m2_s
        points, normals = self.points_and_normals(data)
        jac_c = self._chain_jacobians(data, points)  # (K, 3, C)
        self._qvel[:-1] = data.qvel
        vel = np.einsum("kic,kc->ki", jac_c, self._qvel[self._chains])  # (K, 3)
        v_n = np.einsum("ki,ki->k", vel, normals)
        zero = np.zeros_like(vel)
        drag = -0.5 * rho * (p.drag_area_m2 * np.abs(v_n) * v_n)[:, None] * normals if terms.drag else zero
        if terms.friction:
            v_t = vel - v_n[:, None] * normals
            speed_t = _norm(v_t)[:, 0]
            re = speed_t * p.friction_length_m / nu
            c_f = BLASIUS_COEFFICIENT / np.sqrt(np.maximum(re, 1.0))
            friction = -0.5 * rho * (c_f * p.wetted_area_m2 * speed_t)[:, None] * v_t
        else:
            friction = zero
        momentum = zero
        if terms.added_mass:
            n_dot = self.normal_rates(data, normals, vel)
            momentum = -p.added_mass_kg[:, None] * (
                np.einsum("ki,ki->k", n_dot, vel)[:, None] * normals + v_n[:, None] * n_dot)
            if write:
                jn = np.einsum("ki,kic->kc", normals, jac_c)  # (K, C)
                outer = p.added_mass_kg[:, None, None] * jn[:, :, None] * jn[:, None, :]
                n = len(data.M)
                data.M[:] += np.bincount(self._m_index.ravel(), outer.ravel(), minlength=n + 1)[:n]
                mujoco.mj_factorM(m, data)
            if terms.kirchhoff:
                momentum = momentum + self._rigid_velocity_products(data, points, normals, vel, v_n)
        gnorm = np.linalg.norm(self.gravity)
        if terms.buoyancy and gnorm > 0:
            buoy = np.outer(rho * p.volume_m3, -self.gravity)
        else:
            buoy = zero
        total = drag + friction + momentum + buoy
        if write:
            generalized = np.einsum("kic,ki->kc", jac_c, total)
            data.qfrc_applied[:] = np.bincount(self._chains.ravel(), generalized.ravel(), minlength=m.nv + 1)[: m.nv]
            if terms.added_mass and terms.kirchhoff:
                data.qfrc_applied[:] += self._munk_generalized
        te_force = np.zeros(3)
        if terms.trailing_edge and self.trailing_edge is not None:
            te_force = self._trailing_edge_force(data, write)
        self.last = FluidForces(drag, friction, momentum, buoy, points, normals, vel, te_force)
        return self.last

    def _rigid_velocity_products(self, data: mujoco.MjData, points: np.ndarray, normals: np.ndarray,
                                 vel: np.ndarray, v_n: np.ndarray) -> np.ndarray:
        """Kirchhoff's terms of the rigid panels' added mass (module docstring): returns the
        per-panel forces -m_a (n . a_vp) n and puts the Munk couples' generalized forces into
        ``_munk_generalized``.

        a_vp = dJ/dt qvel of a point on body b is a_o + alpha x r + omega x (omega x r), with a_o
        and alpha the velocity-product accelerations of b's origin (one ``mj_jacDot`` per body),
        omega b's angular velocity and r the point's offset from b's origin.
        """
        p = self.panels
        forces = np.zeros_like(normals)
        self._munk_generalized[:] = 0.0
        for body, k in self._rigid_groups:
            mujoco.mj_jacDot(self.model, data, self._jacp, self._jacr, data.xpos[body], body)
            a_o, alpha = self._jacp @ data.qvel, self._jacr @ data.qvel
            s_omega = _skew(data.cvel[body, :3])
            r = points[k] - data.xpos[body]
            a_vp = a_o + r @ (_skew(alpha) + s_omega @ s_omega).T
            m_a = p.added_mass_kg[k]
            forces[k] = -(m_a * np.einsum("ki,ki->k", normals[k], a_vp))[:, None] * normals[k]
            couple = -((m_a * v_n[k])[:, None] * _cross(vel[k], normals[k])).sum(axis=0)
            mujoco.mj_jacBody(self.model, data, None, self._jacr, body)
            self._munk_generalized += self._jacr.T @ couple
        return forces

    def _chain_jacobians(self, data: mujoco.MjData, points: np.ndarray) -> np.ndarray:
        """Translational Jacobians of the panel points restricted to their chains' DOFs (K, 3, C).

        Only the DOFs on a panel's kinematic chain move it. With slide and hinge joints only (the
        fish), each column is the joint's world axis (slide) or axis x (point - anchor) (hinge),
        vectorised; otherwise mj_jac per panel. A dummy column (index nv, zero) pads short chains.
        """
        if self._hinge is None:
            for k in range(len(self.panels)):
                mujoco.mj_jac(self.model, data, self._jac[k], None, points[k], int(self.panels.body[k]))
            jac = np.concatenate([self._jac, np.zeros((len(self.panels), 3, 1))], axis=2)
            return np.take_along_axis(jac, self._chains[:, None, :], axis=2)
        self._axes[:-1], self._anchors[:-1] = data.xaxis, data.xanchor  # last row: padding, zero
        axes = self._axes[self._chain_joints]  # (K, C, 3)
        anchors = self._anchors[self._chain_joints]
        columns = np.where(self._hinge[:, :, None], _cross(axes, points[:, None, :] - anchors), axes)
        return columns.transpose(0, 2, 1)

    def _trailing_edge_force(self, data: mujoco.MjData, write: bool = True) -> np.ndarray:
        te = self.trailing_edge
        r = data.xmat[te.body].reshape(3, 3)
        point = data.xpos[te.body] + r @ te.local_point
        tau, n = r @ te.local_tangent, r @ te.local_normal
        mujoco.mj_jac(self.model, data, self._jac_te, None, point, te.body)
        v = self._jac_te @ data.qvel
        u, w = float(v @ tau), float(v @ n)
        m = te.added_mass_per_length_kg_m
        force = m * w * u * n - 0.5 * m * w * w * tau
        if write:
            data.qfrc_applied[:] += self._jac_te.T @ force
        return force

    def normal_rates(self, data: mujoco.MjData, normals: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        """dn/dt of every panel from this step's velocities [1/s] (no finite differences, which
        amplify the solver's round-off by 1/dt).

        Rigid panels: omega x n with omega the body's angular velocity. Ribbon panels:
        n = u / |u| with u = l - (t . l) t (l the lateral body's y axis, t the unit tangent), so
        du/dt = dl/dt - (dt/dt . l + t . dl/dt) t - (t . l) dt/dt and dn/dt = (du/dt - n (n . du/dt)) / |u|.
        """
        p = self.panels
        rates = np.zeros_like(normals)
        rigid = p.vertex < 0
        if rigid.any():
            omega = _angular_velocities(self.model, data, p.body[rigid])
            rates[rigid] = _cross(omega, normals[rigid])
        ribbon = ~rigid
        if ribbon.any():
            x = data.flexvert_xpos
            chord = x[p.neighbours[ribbon, 1]] - x[p.neighbours[ribbon, 0]]
            length = _norm(chord)
            t = chord / length
            dchord = velocities[self._neighbour_panels[:, 1]] - velocities[self._neighbour_panels[:, 0]]
            t_dot = (dchord - t * np.einsum("ki,ki->k", t, dchord)[:, None]) / length
            r = data.xmat[self.lateral_body].reshape(3, 3)
            lateral = r[:, 1]
            omega_l = _angular_velocities(self.model, data, np.array([self.lateral_body]))[0]
            l_dot = _cross(omega_l, lateral)
            tl = t @ lateral
            u = lateral[None, :] - tl[:, None] * t
            u_dot = (l_dot[None, :] - (t_dot @ lateral + t @ l_dot)[:, None] * t - tl[:, None] * t_dot)
            n = normals[ribbon]
            rates[ribbon] = (u_dot - n * np.einsum("ki,ki->k", n, u_dot)[:, None]) / _norm(u)
        return rates
