"""The ship: a hull, its loading condition and the options of the computation.

:class:`Ship` is the one object a user builds.  It holds what describes the
ship and nothing derived; everything else (sections, contours, mass,
restoring) is recomputed from it by :meth:`Ship.geometry`.

Built-in ships (:meth:`Ship.load`):

``"s175"``
    The S-175 container ship at T = 9.5 m even keel, KG = 9.55 m,
    k_xx = 8.331 m, k_yy = k_zz = 42.0 m (the loading condition tabulated
    with the ITTC benchmark model; see the hull's data file), with bilge
    keels 0.35 m wide over the middle quarter of the length (used only when
    Ikeda's roll damping is switched on with ``ikeda_roll_amplitude``).
``"wigley1"`` ... ``"wigley4"``
    Journee's Wigley models (Delft report 909, 1992): L = 3 m, d = 0.1875 m,
    k_yy = 0.75 m, fresh water.  The report's height of the centre of
    gravity was not available to us: G is placed at the height of the centre
    of buoyancy (KG = KB, computed from the offsets).  Head-wave heave and
    pitch depend on KG only through the small term rho g nabla (z_B - z_G) of
    c55 and the lever of the surge loads, which then vanishes; the test suite
    checks that a change of KG by 0.02 m (a tenth of the draught) moves them
    by less than 2 %, also at the pitch resonance at Fn 0.3.  Roll
    and yaw radii (not needed in head waves) are assumed: k_xx = 0.35 B,
    k_zz = k_yy.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from seaway.conventions import G

__all__ = ["Ship", "ShipGeometry"]


@dataclass(frozen=True)
class ShipGeometry:
    """Quantities derived from a :class:`Ship` (recomputed, never stored by the ship).

    Attributes
    ----------
    sections : list
        The :class:`seaway.hull.Section` objects taken into the strip integration.
    x : numpy.ndarray
        Their stations from midship [m].
    x_b : numpy.ndarray
        Stations forward of G [m].
    contours : seaway.excitation.Contours
        Submerged half contours.
    area, centroid_z, half_breadth : numpy.ndarray
        Sectional area [m^2], centroid height above the waterline [m], waterline half breadth [m].
    volume : float
        Displacement volume from the sections (trapezoidal rule) [m^3].
    mass : float
        rho * volume [kg].
    x_g : float
        Centre of gravity forward of midship [m] (at the centre of buoyancy).
    zg : float
        Height of G above the waterline [m].
    bg : numpy.ndarray
        Height of G above each sectional centroid [m].
    restoring : numpy.ndarray
        c_ij (6, 6) [N/m, N, N m].
    gm : float
        Transverse metacentric height from the sections [m].
    mass_matrix : numpy.ndarray
        Solid mass matrix (6, 6) [kg, kg m^2].
    """

    sections: list
    x: np.ndarray
    x_b: np.ndarray
    contours: Any
    area: np.ndarray
    centroid_z: np.ndarray
    half_breadth: np.ndarray
    volume: float
    mass: float
    x_g: float
    zg: float
    bg: np.ndarray
    restoring: np.ndarray
    gm: float
    mass_matrix: np.ndarray


def _positive(name: str, value: Any) -> float:
    if value is None:
        raise ValueError(f"{name} is missing: give it (the radii of gyration are needed for the mass matrix)")
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be a positive length [m], got {value}")
    return v


@dataclass(frozen=True)
class Ship:
    """A hull in a loading condition, with the options of the strip theory computation.

    Parameters
    ----------
    hull : seaway.hull.Hull
        The hull.
    draught : float
        Draught at midship above base [m].
    kg : float
        Centre of gravity above base [m].
    kxx, kyy, kzz : float
        Radii of gyration about the roll, pitch and yaw axes through G [m].
    trim : float
        Trim by the stern [m].
    rho : float, optional
        Water density [kg/m^3]; the hull's by default.
    g : float
        Acceleration of gravity [m/s^2].
    roll_damping_ratio : float
        Additional linear (viscous) roll damping as a fraction of critical,
        b44v = 2 ratio sqrt((I44 + a44) c44), with a44 at the natural roll
        frequency estimate; 0 by default (potential damping only).
    roll_damping_linear : float
        Additional linear (viscous) roll damping b44v [N m s], for instance
        the viscous components of :func:`seaway.ikeda.ikeda` linearised at
        an expected roll amplitude and frequency.
    roll_damping_quadratic : float
        Quadratic roll damping coefficient b44(2) [N m s^2]; linearised with
        the roll amplitude (course text 4.3), which is found by iteration
        for the ``wave_amplitude`` of :func:`seaway.motions.rao`.
    ikeda_roll_amplitude : float
        If positive, the viscous roll damping of Ikeda, Himeno and Tanaka
        (friction, eddy, lift, bilge keels; :func:`seaway.ikeda.ikeda`) is
        added, linearised at this roll amplitude [rad] and at the natural roll
        frequency, for every speed; 0 (default) leaves it out.
    bilge_keel_breadth : float
        Breadth of the bilge keels [m] for Ikeda's damping (0: none).
    bilge_keel_extent : tuple of float, optional
        (x aft, x fore) of the bilge keels from midship [m].
    surge_damping : bool
        Add Troost's viscous surge damping (course text 4.3 and 5).
    n_terms : int
        Number of close-fit mapping coefficients (Ursell-Tasai).
    name : str
        Name of the ship.
    """

    hull: Any
    draught: float
    kg: float
    kxx: float | None
    kyy: float | None
    kzz: float | None
    trim: float = 0.0
    rho: float | None = None
    g: float = G
    roll_damping_ratio: float = 0.0
    roll_damping_linear: float = 0.0
    roll_damping_quadratic: float = 0.0
    ikeda_roll_amplitude: float = 0.0
    bilge_keel_breadth: float = 0.0
    bilge_keel_extent: tuple[float, float] | None = None
    surge_damping: bool = True
    n_terms: int = 10
    name: str = ""
    notes: dict = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        for nm in ("draught", "kg"):
            v = getattr(self, nm)
            if v is None or not math.isfinite(float(v)) or float(v) <= 0:
                raise ValueError(f"{nm} must be a positive height above base [m], got {v}")
        for nm in ("kxx", "kyy", "kzz"):
            _positive(nm, getattr(self, nm))
        if not math.isfinite(float(self.trim)):
            raise ValueError(f"trim must be finite [m], got {self.trim}")
        for nm in ("roll_damping_ratio", "roll_damping_linear", "roll_damping_quadratic", "ikeda_roll_amplitude",
                   "bilge_keel_breadth"):
            v = float(getattr(self, nm))
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{nm} must be >= 0, got {v}")
        if float(self.ikeda_roll_amplitude) > math.pi / 2:
            raise ValueError(f"ikeda_roll_amplitude is in radians and must be below pi/2, got {self.ikeda_roll_amplitude}")
        if self.bilge_keel_extent is not None:
            object.__setattr__(self, "bilge_keel_extent", tuple(float(v) for v in self.bilge_keel_extent))
        if self.rho is None:
            object.__setattr__(self, "rho", float(self.hull.rho))
        if not self.name:
            object.__setattr__(self, "name", str(getattr(self.hull, "name", "ship")))

    # ------------------------------------------------------------------ construction
    @classmethod
    def load(cls, name: str, **options: Any) -> "Ship":
        """A built-in ship in its documented loading condition.

        Parameters
        ----------
        name : str
            ``"s175"``, ``"wigley1"``, ``"wigley2"``, ``"wigley3"`` or ``"wigley4"``.
        **options
            Any other field of :class:`Ship` to override (e.g. ``kg``, ``roll_damping_ratio``).

        Returns
        -------
        Ship
        """
        from seaway import hull as hull_module

        key = str(name).lower().replace("-", "").replace("_", "")
        if key == "s175":
            hull = hull_module.load("s175")
            ld = hull.loading
            args = dict(hull=hull, draught=9.5, kg=9.55 if ld.kg is None else ld.kg,
                        kxx=8.331 if ld.kxx is None else ld.kxx, kyy=42.0 if ld.kyy is None else ld.kyy,
                        kzz=42.0 if ld.kzz is None else ld.kzz, name="S-175",
                        bilge_keel_breadth=0.35, bilge_keel_extent=(-0.125 * 175.0, 0.125 * 175.0))
        elif key in ("wigley1", "wigley2", "wigley3", "wigley4"):
            hull = hull_module.load(key)
            kb = float(hull.hydrostatics(0.1875).kb)
            args = dict(hull=hull, draught=0.1875, kg=kb, kxx=0.35 * hull.breadth, kyy=0.75, kzz=0.75,
                        name=hull.name,
                        notes={"kg": "assumed at the centre of buoyancy (KG = KB); report 909's KG not available",
                               "kxx": "assumed 0.35 B", "kzz": "assumed equal to kyy"})
        else:
            raise ValueError(f"unknown built-in ship {name!r}; choose 's175', 'wigley1', 'wigley2', 'wigley3' "
                             "or 'wigley4', or read a TOML ship file with Ship.from_toml")
        args.update(options)
        return cls(**args)

    @classmethod
    def from_toml(cls, path: str | Path, **options: Any) -> "Ship":
        """Read a ship file: the hull's TOML format plus an optional ``[options]`` table.

        ``[loading]`` must give ``kg`` and the radii ``kxx``, ``kyy``, ``kzz``;
        ``[ship]`` the ``draught``.  ``[options]`` may set ``trim``,
        ``roll_damping_ratio``, ``roll_damping_linear``, ``roll_damping_quadratic``,
        ``ikeda_roll_amplitude``, ``bilge_keel_breadth``, ``bilge_keel_extent``,
        ``surge_damping``, ``n_terms``.

        Parameters
        ----------
        path : str or pathlib.Path
            The TOML file.
        **options
            Fields overriding the file.

        Returns
        -------
        Ship
        """
        import tomllib

        from seaway.hull import read_ship

        path = Path(path)
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
        hull = read_ship(path)
        ld = hull.loading
        opts = dict(data.get("options", {}))
        known = {"trim", "roll_damping_ratio", "roll_damping_linear", "roll_damping_quadratic", "surge_damping",
                 "n_terms", "ikeda_roll_amplitude", "bilge_keel_breadth", "bilge_keel_extent"}
        unknown = set(opts) - known
        if unknown:
            raise ValueError(f"{path.name}: unknown option(s) {sorted(unknown)} in [options]; known: {sorted(known)}")
        args = dict(hull=hull, draught=hull.draught, kg=ld.kg, kxx=ld.kxx, kyy=ld.kyy, kzz=ld.kzz, **opts)
        args.update(options)
        for nm in ("kg", "kxx", "kyy", "kzz"):
            if args.get(nm) is None:
                raise ValueError(f"{path.name}: [loading] {nm} is missing")
        if args.get("draught") is None:
            raise ValueError(f"{path.name}: [ship] draught is missing")
        return cls(**args)

    def with_options(self, **changes: Any) -> "Ship":
        """A copy with some fields changed (e.g. another loading condition)."""
        return replace(self, **changes)

    # ------------------------------------------------------------------ derived
    @property
    def length(self) -> float:
        """Length between perpendiculars [m]."""
        return float(self.hull.lpp)

    def geometry(self) -> ShipGeometry:
        """Sections, contours, mass, centre of gravity and restoring coefficients.

        Returns
        -------
        ShipGeometry

        Warns
        -----
        UserWarning
            If the transverse metacentric height is negative (KG above the
            metacentre): the lateral equations then have no static
            equilibrium and the sway-roll-yaw results are meaningless, while
            the vertical-plane results are unaffected.
        """
        from seaway.excitation import pad_contours
        from seaway.strip import restoring_matrix, trapezoid_weights

        secs = [s for s in self.hull.sections(self.draught, self.trim) if s.status != "dry"]
        if len(secs) < 2:
            raise ValueError(f"ship {self.name!r}: fewer than two immersed sections at draught {self.draught} m")
        ys, zs = [], []
        for s in secs:
            if s.status == "immersed" and len(s.y) >= 2:
                ys.append(np.asarray(s.y, dtype=float))
                zs.append(np.asarray(s.z, dtype=float))
            else:  # zero breadth: a line on the centre plane, no area, no coefficients
                ys.append(np.zeros(2))
                zs.append(np.array([-float(s.draught), 0.0]))
        contours = pad_contours(ys, zs)
        x = np.array([s.x for s in secs], dtype=float)
        w = trapezoid_weights(x)
        area = contours.area
        volume = float(np.sum(w * area))
        x_g = float(np.sum(w * area * x) / volume)
        # the sections' waterline at G (trim: local waterline height above base)
        waterline_g = float(np.interp(x_g, x, [s.waterline for s in secs]))
        zg = float(self.kg) - waterline_g
        bg = zg - contours.centroid_z
        x_b = x - x_g
        c = restoring_matrix(x_b, contours.half_breadth, area, contours.centroid_z, zg, self.rho, self.g)
        mass = float(self.rho) * volume
        gm = c[3, 3] / (float(self.rho) * self.g * volume)
        if gm < 0:
            warnings.warn(f"ship {self.name!r}: negative metacentric height GM = {gm:.4g} m (KG = {self.kg} m is "
                          "above the metacentre); roll has no restoring and the lateral motions are meaningless",
                          UserWarning, stacklevel=2)
        mm = np.diag([mass, mass, mass, mass * self.kxx ** 2, mass * self.kyy ** 2, mass * self.kzz ** 2])
        return ShipGeometry(sections=secs, x=x, x_b=x_b, contours=contours, area=area,
                            centroid_z=contours.centroid_z, half_breadth=contours.half_breadth, volume=volume,
                            mass=mass, x_g=x_g, zg=zg, bg=bg, restoring=c, gm=float(gm), mass_matrix=mm)
