"""Units, axes, constants and names used throughout seaway.

Everything a user needs to compare seaway's numbers with another code is
stated here once; the book's appendix on conventions prints this module.

Units
    SI throughout: metres, seconds, kilograms, newtons, radians.  The one
    exception at the user-facing edge is the wave heading, which is given in
    degrees and converted in one place (:func:`heading_to_radians`).

Axes
    As in Journee's course text: a right-handed system O(x, y, z) moving
    with the mean forward speed of the ship, x forward, y to port, z up,
    with the (x, y) plane in the still water surface.  G(x_b, y_b, z_b) is
    the same system translated to the centre of gravity.  Rotations are
    positive right-handed about these axes: roll about x (starboard side
    down is positive), pitch about y (bow down is positive), yaw about z
    (bow to port is positive).

Degrees of freedom
    Numbered 1 to 6 in the text, named here in :data:`DOF`: surge, sway,
    heave, roll, pitch, yaw.

Heading
    mu is the angle between the ship's speed vector and the direction in
    which the waves travel: 180 deg is head waves, 0 deg following waves,
    90 deg beam waves coming from starboard (waves travelling to port).
    The encounter frequency is omega_e = omega - k V cos(mu).

Harmonic convention
    The undisturbed wave elevation at G is zeta = zeta_a cos(omega_e t); a
    motion is x = x_a cos(omega_e t + eps), so a positive phase lag eps
    means the motion leads the wave.  Complex amplitudes X = x_a exp(i eps)
    give x(t) = Re{X exp(+i omega_e t)}.  Codes that use exp(-i omega t),
    such as capytaine, hold the complex conjugate: X_capytaine = conj(X).
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np

#: Acceleration of gravity [m/s^2] (the value of the course text).
G: Final[float] = 9.81
#: Density of sea water [kg/m^3].
RHO_SEA: Final[float] = 1025.0
#: Density of fresh water [kg/m^3] (model basins).
RHO_FRESH: Final[float] = 1000.0
#: Density of air [kg/m^3] (15 deg C, sea level).
RHO_AIR: Final[float] = 1.225
#: Kinematic viscosity of sea water at 15 deg C [m^2/s] (ITTC 2011 fresh and sea water table).
NU_SEA: Final[float] = 1.1883e-6
#: Kinematic viscosity of fresh water at 15 deg C [m^2/s] (ITTC 2011 table).
NU_FRESH: Final[float] = 1.1386e-6
#: One knot [m/s].
KNOT: Final[float] = 1852.0 / 3600.0

#: Degrees of freedom in the order of the course text (1 ... 6).
DOF: Final[tuple[str, ...]] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: Translational degrees of freedom.
TRANSLATIONS: Final[tuple[str, ...]] = DOF[:3]
#: Rotational degrees of freedom.
ROTATIONS: Final[tuple[str, ...]] = DOF[3:]
#: The symmetric (vertical-plane) modes, coupled with each other.
SYMMETRIC_DOF: Final[tuple[str, ...]] = ("surge", "heave", "pitch")
#: The antisymmetric (lateral) modes, coupled with each other.
ANTISYMMETRIC_DOF: Final[tuple[str, ...]] = ("sway", "roll", "yaw")

#: Names and units of labelled results: variable or coordinate -> (units, long name).
#: Coordinate and dimension names follow capytaine where capytaine has one.
NAMES: Final[dict[str, tuple[str, str]]] = {
    # coordinates
    "omega": ("rad/s", "wave frequency"),
    "omega_e": ("rad/s", "encounter frequency"),
    "wave_number": ("rad/m", "wave number"),
    "wavelength": ("m", "wave length"),
    "heading": ("deg", "wave heading (180 = head waves)"),
    "speed": ("m/s", "forward speed"),
    "depth": ("m", "water depth"),
    "x": ("m", "longitudinal position of a station (from midship, forward positive)"),
    "dof": ("", "degree of freedom"),
    "radiating_dof": ("", "degree of freedom of the forced motion"),
    "influenced_dof": ("", "degree of freedom of the resulting load"),
    "mode": ("", "mode of a two-dimensional section"),
    "radiating_mode": ("", "mode of the oscillating two-dimensional section"),
    # results
    "added_mass": ("kg, kg m or kg m^2 (per metre for sections)", "added mass"),
    "radiation_damping": ("kg/s, kg m/s or kg m^2/s (per metre for sections)", "radiation (potential) damping"),
    "restoring": ("N/m, N or N m", "hydrostatic restoring coefficient"),
    "excitation_force": ("N/m or N (per metre of wave amplitude)", "wave exciting force or moment"),
    "rao": ("m/m or rad/m", "response amplitude operator (complex, per metre of wave amplitude)"),
    "wave_amplitude_ratio": ("m/m or m/rad", "radiated wave amplitude per unit motion amplitude"),
    "spectral_density": ("m^2 s", "spectral density"),
}

#: SI units of each degree of freedom's motion per metre of wave amplitude.
RAO_UNITS: Final[dict[str, str]] = {
    "surge": "m/m", "sway": "m/m", "heave": "m/m",
    "roll": "rad/m", "pitch": "rad/m", "yaw": "rad/m",
}


def attrs(name: str) -> dict[str, str]:
    """Return the ``units`` and ``long_name`` attributes for a labelled result.

    Parameters
    ----------
    name : str
        A key of :data:`NAMES`.

    Returns
    -------
    dict
        ``{"units": ..., "long_name": ...}``, ready for an xarray ``attrs``.
    """
    try:
        units, long_name = NAMES[name]
    except KeyError:
        raise KeyError(f"no units are defined for {name!r}; known names: {sorted(NAMES)}") from None
    return {"units": units, "long_name": long_name}


def heading_to_radians(heading_deg: float | np.ndarray) -> np.ndarray:
    """Convert a wave heading from degrees (the public API) to radians.

    Parameters
    ----------
    heading_deg : float or array_like
        Heading mu [deg], 180 = head waves, 0 = following waves.  Any finite
        value is accepted and kept as it is (370 deg is 10 deg).

    Returns
    -------
    numpy.ndarray
        Heading [rad].

    Raises
    ------
    ValueError
        If a heading is not finite.
    """
    mu = np.asarray(heading_deg, dtype=float)
    if not np.all(np.isfinite(mu)):
        raise ValueError(f"heading must be finite degrees, got {heading_deg}")
    return np.deg2rad(mu)


def to_capytaine(complex_amplitude: complex | np.ndarray) -> np.ndarray:
    """Convert a complex amplitude from seaway's exp(+i omega t) to capytaine's exp(-i omega t).

    Parameters
    ----------
    complex_amplitude : complex or array_like
        X with x(t) = Re{X exp(i omega t)}.

    Returns
    -------
    numpy.ndarray
        conj(X), so that x(t) = Re{conj(X) exp(-i omega t)}.
    """
    return np.conj(np.asarray(complex_amplitude))


def from_capytaine(complex_amplitude: complex | np.ndarray) -> np.ndarray:
    """Convert a complex amplitude from capytaine's exp(-i omega t) to seaway's exp(+i omega t).

    Parameters
    ----------
    complex_amplitude : complex or array_like
        X_c with x(t) = Re{X_c exp(-i omega t)}.

    Returns
    -------
    numpy.ndarray
        conj(X_c).
    """
    return np.conj(np.asarray(complex_amplitude))


def knots(speed_kn: float | np.ndarray) -> np.ndarray:
    """Convert a speed from knots to m/s.

    Parameters
    ----------
    speed_kn : float or array_like
        Speed [kn].

    Returns
    -------
    numpy.ndarray
        Speed [m/s].
    """
    return np.asarray(speed_kn, dtype=float) * KNOT


def froude_number(speed: float | np.ndarray, length: float, g: float = G) -> np.ndarray:
    """Froude number V / sqrt(g L).

    Parameters
    ----------
    speed : float or array_like
        Forward speed V [m/s].
    length : float
        Ship length L [m], positive.
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Froude number [-].
    """
    if not length > 0:
        raise ValueError(f"length must be positive, got {length}")
    return np.asarray(speed, dtype=float) / math.sqrt(g * length)
