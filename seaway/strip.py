"""Strip theory: from sectional coefficients to the ship's a_ij, b_ij, c_ij (course text chapters 3 and 5).

Every cross section of the hull is treated as part of an infinitely long
cylinder whose two-dimensional added mass M'(x) and damping N'(x) are known
for the section modes

    surge (an equivalent longitudinal mode, see :func:`surge_sectional_coefficients`),
    sway (of the waterline point O of the section), heave, roll (about O),

collected in 4 x 4 matrices A(x) and B(x) (sway and roll are coupled by
M'_24 = M'_42).  The rigid-body motion xi = (x, y, z, phi, theta, psi) of the
ship about its centre of gravity G gives the section-mode displacements

    eta(x_b) = T(x_b) xi,     T = [[1, 0, 0, 0, -bG, 0],      (surge at the centroid b of the section)
                                   [0, 1, 0, zG,  0, x_b],    (sway of O)
                                   [0, 0, 1, 0, -x_b, 0],     (heave)
                                   [0, 0, 0, 1,  0,  0]]      (roll)

with x_b the distance of the section forward of G, zG the height of G above
the still water line (negative below) and bG the height of G above the
centroid of the submerged section.  The ship moving with speed V sees the
water stream past it, so the relative motion of the water particles at the
section is found with the operator D/Dt = d/dt - V d/dx_b, in the frequency
domain i omega_e - V d/dx_b.  The sectional loads of the two strip theories
of the course text (section 3, "ordinary" after Korvin-Kroukovsky and Jacobs
1957, "modified" after Tasai 1969) are

    ordinary:  f = -D/Dt{A D eta/Dt} - B D eta/Dt,
    modified:  f = -D/Dt{(A + B / (i omega_e)) D eta/Dt},

and the loads on the ship are the virtual-work sums F = int T^T f dx_b.  With
the end terms excluded (the course text's choice: the integrals run over a
region slightly longer than the ship, in which the sectional coefficients
fall to zero), an integration by parts removes every derivative of the
sectional coefficients.  What is left, derived in the book (chapter 5), is

    F = -Z xi,   Z = int (i omega_e T + V T')^T A~ (i omega_e T - V T') dx_b
                     + int T^T B~ (i omega_e T - V T') dx_b,

with A~ = A, B~ = B (ordinary) or A~ = A + B / (i omega_e), B~ = 0 (modified)
and T' = dT/dx_b.  The hydromechanic coefficients follow as

    a_ij = -Re(Z_ij) / omega_e^2,    b_ij = Im(Z_ij) / omega_e,

so that, as in the course text, the speed-dependent terms proportional to a
displacement are carried in a_ij.  At V = 0 the two theories are identical.
Zero-speed added mass and damping of the sections are evaluated at the
absolute value of omega_e; a negative omega_e (a ship overtaking following
waves) then gives the complex conjugate impedance, which is the same real
motion.

The restoring coefficients c_ij are those of the hydrostatics
(:func:`restoring_matrix`), integrated over the same sections and with the
same quadrature as the wave loads, so that the long-wave limits hold exactly.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import xarray as xr

from seaway.conventions import DOF, G, RHO_SEA, attrs

__all__ = [
    "SECTION_MODES",
    "trapezoid_weights",
    "kinematic_matrices",
    "section_matrices",
    "strip_integrals",
    "impedance",
    "hydromechanic_coefficients",
    "restoring_matrix",
    "surge_sectional_coefficients",
    "interpolate_sectional",
]

#: Modes of the two-dimensional sections, in the order of the 4 x 4 sectional matrices.
SECTION_MODES: tuple[str, ...] = ("surge", "sway", "heave", "roll")
#: Mode names of :func:`seaway.sections.coefficients` and their place (row, column) in the 4 x 4 matrix.
_MODE_INDEX: dict[str, tuple[tuple[int, int], ...]] = {
    "surge": ((0, 0),),
    "sway": ((1, 1),),
    "heave": ((2, 2),),
    "roll": ((3, 3),),
    "sway_roll": ((1, 3), (3, 1)),
}
_THEORIES = ("ordinary", "modified")


def _check_theory(theory: str) -> str:
    if theory not in _THEORIES:
        raise ValueError(f"theory must be 'ordinary' or 'modified', got {theory!r}")
    return theory


def trapezoid_weights(x: np.ndarray) -> np.ndarray:
    """Weights w of the trapezoidal rule, sum(w f) = int f dx, over stations x.

    Parameters
    ----------
    x : numpy.ndarray
        Station positions [m], strictly increasing, at least two.

    Returns
    -------
    numpy.ndarray
        Weights [m], same shape as x.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 2:
        raise ValueError(f"need at least two stations, got x = {x}")
    dx = np.diff(x)
    if np.any(dx <= 0):
        i = int(np.argmax(dx <= 0))
        raise ValueError(f"stations must be strictly increasing; x[{i + 1}] = {x[i + 1]} <= x[{i}] = {x[i]}")
    w = np.zeros_like(x)
    w[:-1] += 0.5 * dx
    w[1:] += 0.5 * dx
    return w


def kinematic_matrices(x_b: np.ndarray, zg: float, bg: np.ndarray | float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Matrices T(x_b) and T'(x_b) = dT/dx_b mapping the ship's six motions to the section modes.

    Parameters
    ----------
    x_b : numpy.ndarray
        Station positions forward of the centre of gravity G [m], shape (nx,).
    zg : float
        Height of G above the still water line [m] (negative when G is below it).
    bg : float or numpy.ndarray
        Height of G above the centroid of each submerged section [m], shape () or (nx,).

    Returns
    -------
    T, dT : numpy.ndarray
        Shape (nx, 4, 6): rows are the section modes :data:`SECTION_MODES`,
        columns the degrees of freedom :data:`seaway.conventions.DOF`.
        ``dT`` holds the derivative along x_b (the derivative of bG by
        finite differences).
    """
    x_b = np.asarray(x_b, dtype=float)
    nx = x_b.size
    bg = np.broadcast_to(np.asarray(bg, dtype=float), (nx,))
    T = np.zeros((nx, 4, 6))
    T[:, 0, 0] = 1.0
    T[:, 0, 4] = -bg
    T[:, 1, 1] = 1.0
    T[:, 1, 3] = zg
    T[:, 1, 5] = x_b
    T[:, 2, 2] = 1.0
    T[:, 2, 4] = -x_b
    T[:, 3, 3] = 1.0
    dT = np.zeros_like(T)
    if nx >= 2:
        dT[:, 0, 4] = -np.gradient(bg, x_b)
    dT[:, 1, 5] = 1.0
    dT[:, 2, 4] = -1.0
    return T, dT


def section_matrices(sectional: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """Collect sectional added mass and damping into 4 x 4 matrices over the section modes.

    Parameters
    ----------
    sectional : xarray.Dataset
        ``added_mass`` and ``damping`` (per unit length) over ``omega``,
        ``x`` and ``mode``; modes from ``"surge"``, ``"sway"``, ``"heave"``,
        ``"roll"``, ``"sway_roll"`` (missing modes count as zero).

    Returns
    -------
    A, B : numpy.ndarray
        Shape (n_omega, nx, 4, 4) [kg/m, kg m/m, kg m^2/m and per second for B].
    """
    for name in ("added_mass", "damping"):
        if name not in sectional:
            raise ValueError(f"sectional coefficients need the variable {name!r}")
    modes = [str(m) for m in sectional["mode"].values]
    unknown = set(modes) - set(_MODE_INDEX)
    if unknown:
        raise ValueError(f"unknown section mode(s) {sorted(unknown)}; expected some of {sorted(_MODE_INDEX)}")
    am = sectional["added_mass"].transpose("omega", "x", "mode").values
    dm = sectional["damping"].transpose("omega", "x", "mode").values
    if not (np.all(np.isfinite(am)) and np.all(np.isfinite(dm))):
        bad = sectional["x"].values[np.any(~np.isfinite(am) | ~np.isfinite(dm), axis=(0, 2))]
        raise ValueError(f"sectional coefficients are not finite at station(s) x = {bad.tolist()}")
    shape = am.shape[:2] + (4, 4)
    A = np.zeros(shape)
    B = np.zeros(shape)
    for j, mode in enumerate(modes):
        for r, c in _MODE_INDEX[mode]:
            A[..., r, c] = am[..., j]
            B[..., r, c] = dm[..., j]
    return A, B


def strip_integrals(x_b: np.ndarray, A: np.ndarray, B: np.ndarray, zg: float,
                    bg: np.ndarray | float = 0.0) -> dict[str, np.ndarray]:
    """Integrals over the length of T^T A T, T^T A T', T'^T A T, T'^T A T' (and the same for B).

    Parameters
    ----------
    x_b : numpy.ndarray
        Stations forward of G [m], shape (nx,).
    A, B : numpy.ndarray
        Sectional matrices, shape (..., nx, 4, 4).
    zg : float
        Height of G above the still water line [m].
    bg : float or numpy.ndarray
        Height of G above the sectional centroids [m].

    Returns
    -------
    dict
        Keys ``"A_TT"``, ``"A_TD"``, ``"A_DT"``, ``"A_DD"``, ``"B_TT"``, ...
        (T for T, D for T'), each of shape (..., 6, 6), influenced DOF first.
    """
    w = trapezoid_weights(x_b)
    T, dT = kinematic_matrices(x_b, zg, bg)
    out = {}
    for name, S in (("A", A), ("B", B)):
        Sw = S * w[:, None, None]
        for left, L in (("T", T), ("D", dT)):
            for right, R in (("T", T), ("D", dT)):
                out[f"{name}_{left}{right}"] = np.einsum("xmi,...xmn,xnj->...ij", L, Sw, R, optimize=True)
    return out


def impedance(integrals: dict[str, np.ndarray], omega_e: np.ndarray, speed: np.ndarray,
              theory: str = "modified") -> np.ndarray:
    """Hydromechanic impedance Z, with the load on the ship F = -Z xi.

    Parameters
    ----------
    integrals : dict
        From :func:`strip_integrals`, arrays (..., 6, 6) evaluated at |omega_e|.
    omega_e : numpy.ndarray
        Encounter frequency [rad/s] (signed), broadcast with the leading dims.
    speed : numpy.ndarray
        Forward speed [m/s], broadcast with omega_e.
    theory : {"modified", "ordinary"}
        Strip theory of the course text.

    Returns
    -------
    numpy.ndarray
        Z [N/m ...], complex, shape (..., 6, 6): Z = -omega_e^2 a + i omega_e b.
    """
    _check_theory(theory)
    w = np.asarray(omega_e, dtype=float)[..., None, None]
    v = np.asarray(speed, dtype=float)[..., None, None]
    if np.any(w == 0):
        raise ValueError("omega_e = 0: the strip theory coefficients are undefined at zero encounter frequency")
    iw = 1j * w

    def quad(S: str) -> np.ndarray:
        # (i w T + V T')^T S (i w T - V T')
        I = integrals
        return (iw * iw * I[f"{S}_TT"] - iw * v * I[f"{S}_TD"] + v * iw * I[f"{S}_DT"] - v * v * I[f"{S}_DD"])

    if theory == "ordinary":
        return quad("A") + (iw * integrals["B_TT"] - v * integrals["B_TD"])
    return quad("A") + quad("B") / iw


def interpolate_sectional(omega_grid: np.ndarray, values: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """Cubic-spline interpolation of coefficients along their first (frequency) axis.

    The spline is a linear operator on the data, so interpolating sectional
    coefficients and then integrating over the length equals integrating
    first and interpolating after.

    Parameters
    ----------
    omega_grid : numpy.ndarray
        Frequencies at which the values are known [rad/s], increasing.
    values : numpy.ndarray
        Shape (n_grid, ...).
    omega : numpy.ndarray
        Frequencies wanted [rad/s]; their absolute values are used.

    Returns
    -------
    numpy.ndarray
        Shape omega.shape + values.shape[1:].

    Raises
    ------
    ValueError
        If an |omega| lies outside the grid (no extrapolation).
    """
    from scipy.interpolate import CubicSpline

    omega_grid = np.asarray(omega_grid, dtype=float)
    a = np.abs(np.asarray(omega, dtype=float))
    lo, hi = omega_grid[0], omega_grid[-1]
    tol = 1e-9 * max(hi, 1.0)
    bad = (a < lo - tol) | (a > hi + tol)
    if np.any(bad):
        raise ValueError(f"encounter frequency |omega_e| = {a[bad].flat[0]:.6g} rad/s lies outside the computed "
                         f"section data [{lo:.6g}, {hi:.6g}] rad/s")
    if omega_grid.size == 1:
        return np.broadcast_to(values[0], a.shape + values.shape[1:]).copy()
    if omega_grid.size < 4:
        flat = values.reshape(values.shape[0], -1)
        out = np.stack([np.interp(a.ravel(), omega_grid, flat[:, j]) for j in range(flat.shape[1])], axis=-1)
        return out.reshape(a.shape + values.shape[1:])
    spline = CubicSpline(omega_grid, values, axis=0)
    return spline(np.clip(a, lo, hi))


def hydromechanic_coefficients(sectional: xr.Dataset, omega_e: np.ndarray, speed: float | np.ndarray = 0.0, *,
                               zg: float = 0.0, x_g: float = 0.0, bg: np.ndarray | float = 0.0,
                               theory: str = "modified") -> xr.Dataset:
    """Added mass a_ij and damping b_ij of the ship from sectional coefficients.

    Parameters
    ----------
    sectional : xarray.Dataset
        ``added_mass`` and ``damping`` per unit length over ``omega`` (the
        frequencies at which the sections were computed), ``x`` (stations
        from midship, forward positive [m]) and ``mode``.
    omega_e : array_like
        Encounter frequencies [rad/s], 1-D, none zero; |omega_e| must lie within the section data.
    speed : float or array_like
        Forward speed [m/s], >= 0 (scalar, or 1-D: then a ``speed`` dimension).
    zg : float
        Height of G above the still water line [m].
    x_g : float
        Position of G forward of midship [m].
    bg : float or array_like
        Height of G above the sectional centroids [m], per station.
    theory : {"modified", "ordinary"}

    Returns
    -------
    xarray.Dataset
        ``added_mass`` and ``radiation_damping`` over (``speed``),
        ``omega_e``, ``influenced_dof``, ``radiating_dof``.
    """
    _check_theory(theory)
    omega_e = np.atleast_1d(np.asarray(omega_e, dtype=float))
    speed_arr = np.asarray(speed, dtype=float)
    if np.any(~np.isfinite(speed_arr)) or np.any(speed_arr < 0):
        raise ValueError(f"speed must be finite and >= 0 [m/s], got {speed}")
    if np.any(omega_e == 0):
        raise ValueError("omega_e contains 0: the coefficients are undefined at zero encounter frequency")
    A, B = section_matrices(sectional)
    x_b = sectional["x"].values - x_g
    ints = strip_integrals(x_b, A, B, zg, bg)
    grid = sectional["omega"].values
    ints_e = {k: interpolate_sectional(grid, v, omega_e) for k, v in ints.items()}
    v = speed_arr.reshape(speed_arr.shape + (1,))   # a trailing axis for omega_e
    ints_b = {k: val[None] if speed_arr.ndim else val for k, val in ints_e.items()}
    Z = impedance(ints_b, omega_e, v, theory)
    a = -Z.real / omega_e[..., None, None] ** 2
    b = Z.imag / omega_e[..., None, None]
    dims = ("speed", "omega_e", "influenced_dof", "radiating_dof") if speed_arr.ndim else \
        ("omega_e", "influenced_dof", "radiating_dof")
    coords: dict[str, Any] = {"omega_e": ("omega_e", omega_e, attrs("omega_e")),
                              "influenced_dof": list(DOF), "radiating_dof": list(DOF)}
    if speed_arr.ndim:
        coords["speed"] = ("speed", speed_arr, attrs("speed"))
    ds = xr.Dataset({"added_mass": (dims, a, attrs("added_mass")),
                     "radiation_damping": (dims, b, attrs("radiation_damping"))}, coords=coords)
    ds.attrs["theory"] = theory
    return ds


def restoring_matrix(x_b: np.ndarray, half_breadth: np.ndarray, area: np.ndarray, centroid_z: np.ndarray,
                     zg: float, rho: float = RHO_SEA, g: float = G) -> np.ndarray:
    """Hydrostatic restoring coefficients c_ij about G from the sections.

    c33 = rho g int 2 y_w dx, c35 = c53 = -rho g int 2 y_w x_b dx,
    c44 = rho g [int (2/3) y_w^3 dx + int A (z_b - z_G) dx] = rho g nabla GM,
    c55 = rho g [int 2 y_w x_b^2 dx + int A (z_b - z_G) dx], the others zero.
    The integrals use the trapezoidal rule over the stations, as the wave
    loads do.

    Parameters
    ----------
    x_b : numpy.ndarray
        Stations forward of G [m].
    half_breadth : numpy.ndarray
        Waterline half breadths y_w [m].
    area : numpy.ndarray
        Submerged sectional areas (both sides) [m^2].
    centroid_z : numpy.ndarray
        Heights of the sectional centroids above the waterline [m] (negative).
    zg : float
        Height of G above the still water line [m].
    rho : float
        Water density [kg/m^3].
    g : float
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Shape (6, 6) [N/m, N, N m].
    """
    w = trapezoid_weights(x_b)
    yw = np.asarray(half_breadth, dtype=float)
    A = np.asarray(area, dtype=float)
    zb = np.asarray(centroid_z, dtype=float)
    c = np.zeros((6, 6))
    rg = rho * g
    c[2, 2] = rg * np.sum(w * 2 * yw)
    c[2, 4] = c[4, 2] = -rg * np.sum(w * 2 * yw * x_b)
    lever = np.sum(w * A * (zb - zg))
    c[3, 3] = rg * (np.sum(w * 2.0 / 3.0 * yw ** 3) + lever)
    c[4, 4] = rg * (np.sum(w * 2 * yw * x_b ** 2) + lever)
    return c


def surge_sectional_coefficients(area: np.ndarray, x_b: np.ndarray, length: float, breadth: float,
                                 draught: float, block_coefficient: float, omega: np.ndarray,
                                 sway_coefficients: Any) -> tuple[np.ndarray, np.ndarray]:
    """Sectional surge added mass and damping from an equivalent longitudinal section.

    The course text (sections 5 and 6, after Journee 1992) replaces the ship
    in surge by a longitudinal section of length L, draught T and area
    coefficient C_B, swaying in its own plane; its two-dimensional sway
    coefficients, times the breadth B, give the surge coefficients of the
    ship.  Journee's empirical three-dimensional correction is not
    published in the course text and is not applied (a documented
    simplification); the totals are distributed over the length in
    proportion to the sectional area, so that they act at the sectional
    centroids.

    Parameters
    ----------
    area : numpy.ndarray
        Sectional areas [m^2], shape (nx,).
    x_b : numpy.ndarray
        Stations [m], shape (nx,).
    length, breadth, draught : float
        Main dimensions of the equivalent section [m].
    block_coefficient : float
        Area coefficient of the equivalent section [-].
    omega : numpy.ndarray
        Frequencies [rad/s], shape (n,).
    sway_coefficients : callable
        ``sway_coefficients(half_breadth, draught, area, omega)`` returning
        (added mass, damping) per unit length of a Lewis section in sway,
        arrays of shape (n,).

    Returns
    -------
    M11, N11 : numpy.ndarray
        Shape (n, nx) [kg/m per m, kg/s per m].
    """
    area = np.asarray(area, dtype=float)
    w = trapezoid_weights(x_b)
    volume = np.sum(w * area)
    if not volume > 0:
        raise ValueError("the sections have no submerged volume")
    m22, n22 = sway_coefficients(0.5 * length, draught, block_coefficient * length * draught, omega)
    share = area / volume
    return (np.asarray(m22)[:, None] * breadth) * share[None, :], (np.asarray(n22)[:, None] * breadth) * share[None, :]
