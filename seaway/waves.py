"""Linear (Airy) waves: dispersion, potential, kinematics, pressure, encounter.

Chapter 2 of Journee's course text.  The undisturbed wave travels in the
direction mu relative to the x axis (mu = 180 deg: towards the bow, head
waves for a ship sailing in +x) and is written, in the earth-fixed frame

    zeta = zeta_a cos(omega t - k x cos mu - k y sin mu),

with the velocity potential (z up, z = 0 the still water surface, z = -h
the sea floor)

    Phi = -(g zeta_a / omega) cosh(k (h + z)) / cosh(k h) sin(omega t - k x cos mu - k y sin mu),

so that the linearised Bernoulli equation p = -rho dPhi/dt - rho g z and
the free surface condition zeta = -(1/g) dPhi/dt hold.  In complex form,
with x(t) = Re{X exp(i omega t)} as everywhere in seaway, the complex
amplitudes are

    zeta_hat = zeta_a exp(-i k (x cos mu + y sin mu)),
    phi_hat  = (i g zeta_hat / omega) cosh(k (h + z)) / cosh(k h).

All functions broadcast over their array arguments (numpy rules), take
frequencies in rad/s, depths in m (``numpy.inf`` for deep water) and
headings in degrees.
"""

from __future__ import annotations

import numpy as np

from seaway.conventions import G, RHO_SEA, heading_to_radians

ArrayLike = float | np.ndarray

__all__ = [
    "wave_number",
    "wave_frequency",
    "wavelength",
    "phase_velocity",
    "group_velocity",
    "encounter_frequency",
    "encounter_frequency_derivative",
    "depth_function",
    "elevation",
    "potential",
    "velocity",
    "acceleration",
    "dynamic_pressure",
    "orbit_semi_axes",
]

#: Newton steps after the explicit first guess; each at least squares the error
#: of the previous one, and the first guess is within 0.75 %, so four steps
#: reach machine precision.  Two more are taken as a margin.
_NEWTON_STEPS = 6
#: Above this kh, tanh(kh) equals 1 in double precision.
_DEEP_KH = 20.0


def _check_finite_nonnegative(name: str, value: np.ndarray) -> None:
    if np.any(np.isnan(value)):
        raise ValueError(f"{name} contains NaN")
    if np.any(value < 0):
        bad = value[value < 0].flat[0]
        raise ValueError(f"{name} must be >= 0, got {bad}")


def _check_depth(depth: np.ndarray) -> None:
    if np.any(np.isnan(depth)):
        raise ValueError("depth contains NaN (use numpy.inf for deep water)")
    if np.any(depth <= 0):
        bad = depth[depth <= 0].flat[0]
        raise ValueError(f"depth must be > 0 (numpy.inf for deep water), got {bad}")


def _solve_kh(y: np.ndarray) -> np.ndarray:
    """Solve x tanh(x) = y for x >= 0, elementwise, y >= 0 finite.

    The first guess is Guo's (2002) explicit approximation
    x = y (1 - exp(-y^(5/4)))^(-2/5), followed by Newton steps on
    f(x) = x tanh(x) - y, whose derivative tanh(x) + x / cosh(x)^2 is
    positive for x > 0.  Where y is large the deep-water root x = y is exact
    in double precision.
    """
    x = np.zeros_like(y)
    pos = y > 0
    yp = y[pos]
    with np.errstate(over="ignore"):
        guess = yp / (-np.expm1(-yp**1.25)) ** 0.4
    xp = np.where(yp > _DEEP_KH, yp, guess)
    for _ in range(_NEWTON_STEPS):
        t = np.tanh(xp)
        sech2 = np.where(xp < 350.0, 1.0 / np.cosh(np.minimum(xp, 350.0)) ** 2, 0.0)
        step = (xp * t - yp) / (t + xp * sech2)
        xp = xp - step
    x[pos] = xp
    return x


def wave_number(omega: ArrayLike, depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Wave number from the dispersion relation omega^2 = g k tanh(k h).

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], >= 0.  omega = 0 gives k = 0.
    depth : float or array_like, optional
        Water depth h [m], > 0; ``numpy.inf`` (the default) for deep water,
        where k = omega^2 / g.  Broadcasts against ``omega``.
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Wave number k [rad/m], with the broadcast shape of ``omega`` and
        ``depth``.  The relative residual of the dispersion relation is below
        1e-12 for every k h.

    Raises
    ------
    ValueError
        For a negative or NaN frequency, or a depth that is zero, negative or NaN.

    Examples
    --------
    >>> float(wave_number(0.5))  # deep water: omega^2 / g
    0.02548419979612640...
    """
    omega = np.asarray(omega, dtype=float)
    depth = np.asarray(depth, dtype=float)
    _check_finite_nonnegative("omega", omega)
    _check_depth(depth)
    omega, depth = np.broadcast_arrays(omega, depth)
    k_deep = omega**2 / g
    deep = np.isinf(depth) | (k_deep * np.where(np.isinf(depth), 1.0, depth) > _DEEP_KH)
    k = np.array(k_deep, dtype=float, copy=True)
    finite = ~deep
    if np.any(finite):
        h = depth[finite]
        k[finite] = _solve_kh(k_deep[finite] * h) / h
    return k


def wave_frequency(k: ArrayLike, depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Wave frequency from the wave number, omega = sqrt(g k tanh(k h)).

    Parameters
    ----------
    k : float or array_like
        Wave number [rad/m], >= 0.
    depth : float or array_like, optional
        Water depth [m], > 0, ``numpy.inf`` for deep water.
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Wave frequency omega [rad/s].
    """
    k = np.asarray(k, dtype=float)
    depth = np.asarray(depth, dtype=float)
    _check_finite_nonnegative("k", k)
    _check_depth(depth)
    return np.sqrt(g * k * np.tanh(k * depth))


def wavelength(omega: ArrayLike, depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Wave length 2 pi / k [m] for wave frequency ``omega`` [rad/s] (infinite at omega = 0)."""
    k = wave_number(omega, depth, g)
    with np.errstate(divide="ignore"):
        return 2.0 * np.pi / k


def phase_velocity(omega: ArrayLike, depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Phase velocity c = omega / k.

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], >= 0.
    depth : float or array_like, optional
        Water depth [m], ``numpy.inf`` for deep water.
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Phase velocity [m/s].  At omega = 0 the long-wave limit sqrt(g h)
        (infinite in deep water).
    """
    omega = np.asarray(omega, dtype=float)
    k = wave_number(omega, depth, g)
    depth_b = np.broadcast_to(np.asarray(depth, dtype=float), k.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.where(k > 0, omega / np.where(k > 0, k, 1.0), np.sqrt(g * depth_b))
    return c


def group_velocity(omega: ArrayLike, depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Group velocity c_g = d omega / d k = c / 2 (1 + 2 k h / sinh(2 k h)).

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], >= 0.
    depth : float or array_like, optional
        Water depth [m], ``numpy.inf`` for deep water.
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Group velocity [m/s]: c / 2 in deep water, c in the long-wave limit.
    """
    k = wave_number(omega, depth, g)
    c = phase_velocity(omega, depth, g)
    kh2 = 2.0 * k * np.broadcast_to(np.asarray(depth, dtype=float), k.shape)
    with np.errstate(over="ignore", invalid="ignore"):
        ratio = np.where(kh2 < 700.0, kh2 / np.sinh(np.where(kh2 > 0, np.minimum(kh2, 700.0), 1.0)), 0.0)
    ratio = np.where(kh2 == 0.0, 1.0, ratio)
    return 0.5 * c * (1.0 + ratio)


def _check_speed(speed: np.ndarray) -> None:
    if np.any(~np.isfinite(speed)):
        raise ValueError(f"speed must be finite [m/s], got {speed}")
    if np.any(speed < 0):
        raise ValueError(f"speed must be >= 0 [m/s] (the heading gives the direction), got {speed[speed < 0].flat[0]}")


def encounter_frequency(omega: ArrayLike, speed: ArrayLike, heading: ArrayLike,
                        depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Encounter frequency omega_e = omega - k V cos(mu) seen by a ship sailing with speed V.

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], >= 0.
    speed : float or array_like
        Forward speed V [m/s], >= 0.
    heading : float or array_like
        Wave heading mu [deg]: 180 head waves, 0 following waves.
    depth : float or array_like, optional
        Water depth [m], ``numpy.inf`` for deep water.
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        omega_e [rad/s], broadcast over the arguments.  It is negative in
        following waves that are overtaken by the ship (the ship then meets
        the waves from the bow); its absolute value is the frequency of the
        motions.
    """
    omega = np.asarray(omega, dtype=float)
    speed = np.asarray(speed, dtype=float)
    _check_speed(speed)
    mu = heading_to_radians(heading)
    k = wave_number(omega, depth, g)
    return omega - k * speed * np.cos(mu)


def encounter_frequency_derivative(omega: ArrayLike, speed: ArrayLike, heading: ArrayLike,
                                   depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Jacobian d(omega_e)/d(omega) = 1 - V cos(mu) / c_g of the encounter transformation.

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], >= 0.
    speed : float or array_like
        Forward speed V [m/s], >= 0.
    heading : float or array_like
        Wave heading mu [deg].
    depth : float or array_like, optional
        Water depth [m], ``numpy.inf`` for deep water (then 1 - 2 omega V cos(mu) / g).
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        d omega_e / d omega [-].  It vanishes in following waves where the
        group velocity equals V cos(mu): there the encounter spectrum is
        singular.
    """
    speed = np.asarray(speed, dtype=float)
    _check_speed(speed)
    mu = heading_to_radians(heading)
    cg = group_velocity(omega, depth, g)
    with np.errstate(divide="ignore", invalid="ignore"):
        return 1.0 - np.where(np.isinf(cg), 0.0, speed * np.cos(mu) / cg)


def depth_function(k: ArrayLike, z: ArrayLike, depth: ArrayLike = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """Depth decay of the horizontal and vertical motion, cosh and sinh ratios.

    Parameters
    ----------
    k : float or array_like
        Wave number [rad/m].
    z : float or array_like
        Height [m], 0 at the still water surface, negative below, >= -depth.
    depth : float or array_like, optional
        Water depth [m], ``numpy.inf`` for deep water.

    Returns
    -------
    horizontal, vertical : numpy.ndarray
        cosh(k(h+z)) / cosh(kh), the decay of the potential, of the pressure
        and (times g k / omega) of the horizontal velocity; and
        sinh(k(h+z)) / cosh(kh), that of the vertical velocity.  Both equal
        exp(kz) in deep water.
    """
    k = np.asarray(k, dtype=float)
    z = np.asarray(z, dtype=float)
    h = np.asarray(depth, dtype=float)
    if np.any(z > 1e-12):
        raise ValueError(f"z must be <= 0 (below the still water surface), got {z[z > 1e-12].flat[0]}")
    if np.any(np.isfinite(h) & (z < -h - 1e-12)):
        raise ValueError("z lies below the sea floor (z < -depth)")
    kb, zb, hb = np.broadcast_arrays(k, z, h)
    deep = np.isinf(hb) | (kb * np.where(np.isinf(hb), 0.0, hb) > _DEEP_KH)
    ez = np.exp(kb * zb)
    hh = np.where(deep, 0.0, hb)
    # finite depth, written with exponentials to avoid overflow:
    # cosh(k(h+z))/cosh(kh) = (e^{kz} + e^{-k(2h+z)}) / (1 + e^{-2kh})
    e2 = np.exp(-2.0 * kb * hh)
    ezm = np.exp(-kb * (2.0 * hh + zb))
    horiz = np.where(deep, ez, (ez + ezm) / (1.0 + e2))
    vert = np.where(deep, ez, (ez - ezm) / (1.0 + e2))
    return horiz, vert


def _phase(k: np.ndarray, x: np.ndarray, y: np.ndarray, mu: np.ndarray) -> np.ndarray:
    return np.exp(-1j * k * (x * np.cos(mu) + y * np.sin(mu)))


def elevation(omega: ArrayLike, x: ArrayLike = 0.0, y: ArrayLike = 0.0, heading: ArrayLike = 180.0,
              amplitude: float = 1.0, depth: ArrayLike = np.inf, g: float = G) -> np.ndarray:
    """Complex amplitude of the wave elevation, zeta_hat = zeta_a exp(-i k (x cos mu + y sin mu)).

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s].
    x, y : float or array_like, optional
        Horizontal position [m].
    heading : float or array_like, optional
        Direction of wave travel mu [deg] relative to the x axis.
    amplitude : float, optional
        Wave amplitude zeta_a [m].
    depth : float or array_like, optional
        Water depth [m].
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Complex elevation [m]; zeta(t) = Re{zeta_hat exp(i omega t)}.
    """
    k = wave_number(omega, depth, g)
    mu = heading_to_radians(heading)
    return amplitude * _phase(k, np.asarray(x, float), np.asarray(y, float), mu)


def potential(omega: ArrayLike, x: ArrayLike = 0.0, y: ArrayLike = 0.0, z: ArrayLike = 0.0,
              heading: ArrayLike = 180.0, amplitude: float = 1.0, depth: ArrayLike = np.inf,
              g: float = G) -> np.ndarray:
    """Complex amplitude of the incident wave potential phi_hat [m^2/s].

    phi_hat = (i g zeta_hat / omega) cosh(k(h+z)) / cosh(kh); see the module
    docstring.  omega must be > 0.
    """
    omega = np.asarray(omega, dtype=float)
    if np.any(omega <= 0):
        raise ValueError("omega must be > 0 for the wave potential")
    k = wave_number(omega, depth, g)
    horiz, _ = depth_function(k, z, depth)
    return 1j * g / omega * elevation(omega, x, y, heading, amplitude, depth, g) * horiz


def velocity(omega: ArrayLike, x: ArrayLike = 0.0, y: ArrayLike = 0.0, z: ArrayLike = 0.0,
             heading: ArrayLike = 180.0, amplitude: float = 1.0, depth: ArrayLike = np.inf,
             g: float = G) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Complex amplitudes of the orbital velocity (u, v, w) [m/s].

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], > 0.
    x, y, z : float or array_like, optional
        Position [m], z <= 0.
    heading : float or array_like, optional
        Direction of wave travel [deg].
    amplitude : float, optional
        Wave amplitude [m].
    depth : float or array_like, optional
        Water depth [m].
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    u, v, w : numpy.ndarray
        Horizontal components along x and y and the vertical component.  The
        horizontal velocity is in phase with the elevation above it,
        omega zeta_a cosh(k(h+z))/sinh(kh), and the vertical velocity leads
        it by 90 deg, omega zeta_a sinh(k(h+z))/sinh(kh).
    """
    omega = np.asarray(omega, dtype=float)
    k = wave_number(omega, depth, g)
    horiz, vert = depth_function(k, z, depth)
    # omega / tanh(kh) = g k / omega: the horizontal amplitude factor per unit elevation
    with np.errstate(divide="ignore", invalid="ignore"):
        factor = np.where(omega > 0, g * k / np.where(omega > 0, omega, 1.0), 0.0)
    mu = heading_to_radians(heading)
    zeta = elevation(omega, x, y, heading, amplitude, depth, g)
    u_h = factor * horiz * zeta
    w = 1j * factor * vert * zeta
    return u_h * np.cos(mu), u_h * np.sin(mu), w


def acceleration(omega: ArrayLike, x: ArrayLike = 0.0, y: ArrayLike = 0.0, z: ArrayLike = 0.0,
                 heading: ArrayLike = 180.0, amplitude: float = 1.0, depth: ArrayLike = np.inf,
                 g: float = G) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Complex amplitudes of the orbital acceleration [m/s^2]: i omega times :func:`velocity`."""
    omega = np.asarray(omega, dtype=float)
    u, v, w = velocity(omega, x, y, z, heading, amplitude, depth, g)
    return 1j * omega * u, 1j * omega * v, 1j * omega * w


def dynamic_pressure(omega: ArrayLike, x: ArrayLike = 0.0, y: ArrayLike = 0.0, z: ArrayLike = 0.0,
                     heading: ArrayLike = 180.0, amplitude: float = 1.0, depth: ArrayLike = np.inf,
                     rho: float = RHO_SEA, g: float = G) -> np.ndarray:
    """Complex amplitude of the dynamic wave pressure p_hat = rho g zeta_hat cosh(k(h+z))/cosh(kh) [Pa].

    The total pressure is p = -rho g z + Re{p_hat exp(i omega t)}.
    """
    k = wave_number(omega, depth, g)
    horiz, _ = depth_function(k, z, depth)
    return rho * g * elevation(omega, x, y, heading, amplitude, depth, g) * horiz


def orbit_semi_axes(omega: ArrayLike, z: ArrayLike, amplitude: float = 1.0, depth: ArrayLike = np.inf,
                    g: float = G) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal and vertical semi-axes of the elliptic particle orbits [m].

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], > 0.
    z : float or array_like
        Mean height of the particle [m], <= 0.
    amplitude : float, optional
        Wave amplitude [m].
    depth : float or array_like, optional
        Water depth [m].
    g : float, optional
        Acceleration of gravity [m/s^2].

    Returns
    -------
    a, b : numpy.ndarray
        zeta_a cosh(k(h+z))/sinh(kh) and zeta_a sinh(k(h+z))/sinh(kh): circles
        of radius zeta_a exp(kz) in deep water, flattening towards the floor.
    """
    omega = np.asarray(omega, dtype=float)
    if np.any(omega <= 0):
        raise ValueError("omega must be > 0 for particle orbits")
    k = wave_number(omega, depth, g)
    horiz, vert = depth_function(k, z, depth)
    factor = g * k / omega**2  # 1 / tanh(kh)
    return amplitude * factor * horiz, amplitude * factor * vert
