"""Hydrodynamic coefficients from model tests: free decay and forced oscillation.

Course text section 4.1.  A free decay test gives, at the natural frequency
only, the total inertia and the damping of a motion with restoring (heave,
roll, pitch); a forced oscillation test gives added mass, damping and
coupling coefficients at any frequency of oscillation.

Decay model
    (m + a) x'' + b1 x' + b2 x'|x'| + b3 x'^3 + c x = 0, written per unit
    inertia with the nondimensional damping kappa = nu / omega_0, so that
    the equivalent linear kappa at motion amplitude a is

        kappa(a) = kappa1 + kappa2 a + kappa3 a^2,

    with kappa1 = b1 / (2 (m + a) omega_0), kappa2 = 4 b2 / (3 pi (m + a))
    and kappa3 = 3 b3 omega_0 / (8 (m + a)) (equal energy dissipation per
    cycle, see :mod:`seaway.damping`).  This is the representation of the
    text's figure 4.4.

Forced oscillation
    With x = x_a sin(omega t) imposed and the measured load
    F = F_a sin(omega t + eps), the in-phase part gives the inertia and
    stiffness, c - (m + a) omega^2 = F_a cos(eps) / x_a, and the quadrature
    part the damping, b omega = F_a sin(eps) / x_a.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

__all__ = [
    "DECAY_MODELS",
    "DecayAnalysis",
    "decay_analysis",
    "forced_oscillation",
    "static_stiffness",
    "simulate_decay",
    "simulate_forced",
    "kappa_to_damping",
]

#: Fitted terms of kappa(a) by model name: exponent of the mean amplitude of each coefficient.
DECAY_MODELS: dict[str, dict[str, int]] = {
    "linear": {"kappa1": 0},
    "quadratic": {"kappa1": 0, "kappa2": 1},
    "cubic": {"kappa1": 0, "kappa3": 2},
    "quadratic+cubic": {"kappa1": 0, "kappa2": 1, "kappa3": 2},
}


def _time_step(t: np.ndarray) -> float:
    """Return the uniform time step of ``t`` [s] or raise ValueError."""
    if t.ndim != 1 or t.size < 3:
        raise ValueError(f"time t must be a 1-D array of at least 3 samples, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("time t contains non-finite values")
    dt = np.diff(t)
    step = float(np.median(dt))
    if step <= 0:
        raise ValueError("time t must increase")
    bad = np.flatnonzero(np.abs(dt - step) > 1e-6 * step)
    if bad.size:
        i = int(bad[0])
        raise ValueError(
            f"time t must have a uniform step: step {dt[i]} s at sample {i} differs from {step} s"
        )
    return step


def _fill_missing(x: np.ndarray, max_fraction: float = 0.02) -> np.ndarray:
    """Linearly interpolate isolated missing samples (NaN) of a record."""
    missing = ~np.isfinite(x)
    if not missing.any():
        return x
    if missing.mean() > max_fraction:
        raise ValueError(
            f"record x has {int(missing.sum())} missing samples ({100 * missing.mean():.1f} %), "
            f"more than {100 * max_fraction:.0f} % allowed"
        )
    idx = np.arange(x.size)
    out = x.copy()
    out[missing] = np.interp(idx[missing], idx[~missing], x[~missing])
    return out


@dataclass
class DecayAnalysis:
    """Result of :func:`decay_analysis` (all amplitudes in the units of the record).

    Attributes
    ----------
    natural_frequency : float
        Undamped natural frequency omega_0 [rad/s].
    damped_frequency : float
        Frequency of the decaying oscillation omega_d [rad/s].
    kappa : dict
        Fitted coefficients of kappa(a) = kappa1 + kappa2 a + kappa3 a^2
        (only the terms of the chosen model) [-, 1/unit, 1/unit^2].
    kappa_cycles : dict
        The same coefficients from the course text's regression of the
        per-cycle estimates on the mean amplitude (figure 4.4); less precise
        with noisy records than ``kappa``.
    model : str
        Name of the fitted model (a key of :data:`DECAY_MODELS`).
    noise : float
        Standard deviation of the record about the fitted oscillation [unit].
    peak_times, peaks : numpy.ndarray
        Times [s] and signed values [unit] of the successive extremes (offset removed).
    periods : numpy.ndarray
        Periods between extremes of the same sign [s].
    mean_amplitudes : numpy.ndarray
        Mean amplitude of each pair of amplitudes one period apart [unit].
    log_decrements : numpy.ndarray
        ln(a_i / a_(i+2)) of amplitudes one period apart [-].
    kappa_per_cycle : numpy.ndarray
        Nondimensional damping of each pair [-].
    """

    natural_frequency: float
    damped_frequency: float
    kappa: dict[str, float]
    kappa_cycles: dict[str, float]
    model: str
    noise: float
    peak_times: np.ndarray = field(repr=False)
    peaks: np.ndarray = field(repr=False)
    periods: np.ndarray = field(repr=False)
    mean_amplitudes: np.ndarray = field(repr=False)
    log_decrements: np.ndarray = field(repr=False)
    kappa_per_cycle: np.ndarray = field(repr=False)

    def kappa_at(self, amplitude: float | np.ndarray) -> np.ndarray:
        """Fitted kappa at a motion amplitude [unit of the record]."""
        a = np.asarray(amplitude, dtype=float)
        powers = DECAY_MODELS[self.model]
        return sum(self.kappa[name] * a**p for name, p in powers.items())

    def to_dataset(self) -> xr.Dataset:
        """The per-cycle estimates as a labelled Dataset."""
        ds = xr.Dataset(
            {
                "log_decrement": ("cycle", self.log_decrements, {"units": "", "long_name": "logarithmic decrement of double amplitudes one period apart"}),
                "kappa": ("cycle", self.kappa_per_cycle, {"units": "", "long_name": "nondimensional damping kappa = nu / omega_0"}),
            },
            coords={"mean_amplitude": ("cycle", self.mean_amplitudes, {"units": "unit of the record", "long_name": "mean amplitude"})},
            attrs={"natural_frequency": self.natural_frequency, **{k: v for k, v in self.kappa.items()}},
        )
        return ds


def _first_frequency(t: np.ndarray, x: np.ndarray) -> float:
    """Rough frequency [rad/s] of the oscillation: the peak of a zero-padded spectrum."""
    y = x - np.mean(x)
    n = 8 * int(2 ** np.ceil(np.log2(y.size)))
    spec = np.abs(np.fft.rfft(y * np.hanning(y.size), n))
    freq = np.fft.rfftfreq(n, t[1] - t[0])
    spec[0] = 0.0
    return 2 * np.pi * float(freq[np.argmax(spec)])


def _window_fit(t: np.ndarray, x: np.ndarray, centre: float, omega: float, dt: float):
    """Fit c0 + (A + A' tau) cos(omega tau) + (B + B' tau) sin(omega tau), tau = t - centre, over one period.

    Returns the time of the extreme near ``centre`` [s], its signed value
    (offset removed), the local offset, the residual standard deviation and
    the number of samples; None where the window leaves the record.
    """
    half = np.pi / omega
    lo = int(np.ceil((centre - half - t[0]) / dt))
    hi = int(np.floor((centre + half - t[0]) / dt)) + 1
    if lo < 0 or hi > t.size or hi - lo < 8:
        return None
    tt = t[lo:hi] - centre
    c, s = np.cos(omega * tt), np.sin(omega * tt)
    # the amplitude changes across the window (decay): a linear change in
    # amplitude (tau cos, tau sin) keeps that out of A, B and of the residual
    design = np.column_stack([np.ones_like(tt), c, s, tt * c, tt * s])
    coef, *_ = np.linalg.lstsq(design, x[lo:hi], rcond=None)
    c0, a, b = coef[:3]
    resid = x[lo:hi] - design @ coef
    amp = float(np.hypot(a, b))
    shift = float(np.arctan2(b, a)) / omega  # time of the maximum of A cos + B sin
    if abs(shift) > half / 2:  # nearest extreme is a minimum: move by half a period
        shift -= np.sign(shift) * half
        amp = -amp
    return centre + shift, amp, float(c0), float(np.std(resid)), hi - lo


def _fit_envelope(
    t: np.ndarray, a: np.ndarray, sigma: float, omega: float, powers: dict[str, int], start: np.ndarray
) -> dict[str, float]:
    """Fit the averaged envelope equation da/dt = -omega kappa(a) a to all extreme amplitudes.

    Every extreme enters once (the per-cycle ratios use each amplitude twice
    and difference the noise), so the coefficients are far less scattered.
    The fit is in ln a, weighted by a / sigma.
    """
    from scipy.integrate import solve_ivp
    from scipy.optimize import least_squares

    exps = np.array(list(powers.values()))

    def envelope(p: np.ndarray) -> np.ndarray:
        ln_a0, coef = p[0], p[1:]

        def rhs(_t, y):
            amp = np.exp(y[0])
            return [-omega * float(np.sum(coef * amp**exps))]

        sol = solve_ivp(rhs, (0.0, t[-1]), [ln_a0], t_eval=t, rtol=1e-9, atol=1e-12, method="RK45")
        if not sol.success or sol.y.shape[1] != t.size:
            return np.full(t.size, 1e3)
        return sol.y[0]

    weight = a / max(sigma, 1e-12 * a.max())

    def residual(p: np.ndarray) -> np.ndarray:
        return (envelope(p) - np.log(a)) * weight

    p0 = np.concatenate([[np.log(a[0])], start])
    fit = least_squares(residual, p0, x_scale=np.abs(p0) + 1e-3, method="lm")
    return dict(zip(powers, (float(c) for c in fit.x[1:])))


def decay_analysis(
    t: np.ndarray,
    x: np.ndarray,
    model: str = "quadratic",
) -> DecayAnalysis:
    """Analyse a free decay record: extremes, periods, logarithmic decrements and kappa(a).

    Each extreme is measured by a least-squares fit of c0 + A cos + B sin at the
    oscillation frequency (with A and B changing linearly across the window, so
    that the decay within it does not bias them) over the one period centred
    on it, so that a zero
    offset or a slow drift (c0) and noise (all samples of the period take
    part) do not bias the amplitude; this plays the role of the text's double
    amplitudes (course text 4.1).  For amplitudes a_i and a_(i+2) one period apart,

        delta_i = ln(a_i / a_(i+2)),  kappa_i = delta_i / sqrt(4 pi^2 + delta_i^2),

    exact for linear damping (omega_d = omega_0 sqrt(1 - kappa^2)); the text's
    approximation kappa = delta / (2 pi) differs by O(kappa^3).  kappa_i is
    fitted against the mean amplitude (a_i + a_(i+2)) / 2 by weighted least
    squares (weights from the noise of each estimate): that is ``kappa_cycles``.
    ``kappa`` refines it by fitting the averaged envelope equation
    da/dt = -omega_0 kappa(a) a to all amplitudes at once.  The damped period is
    twice the slope of the extreme times against their count, and
    omega_0 = omega_d / sqrt(1 - kappa^2) with the mean kappa.

    Parameters
    ----------
    t : array_like
        Time [s], uniform step.
    x : array_like
        Motion record (any unit: m, rad, deg); a few missing samples (NaN) are
        interpolated.
    model : {"quadratic", "linear", "cubic", "quadratic+cubic"}
        Terms of kappa(a): kappa1 (+ kappa2 a) (+ kappa3 a^2).

    Returns
    -------
    DecayAnalysis

    Raises
    ------
    ValueError
        For a non-uniform time step, a record too short to hold two periods,
        too many missing samples, or a record that does not decay.
    """
    if model not in DECAY_MODELS:
        raise ValueError(f"model must be one of {sorted(DECAY_MODELS)}, got {model!r}")
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.shape != t.shape:
        raise ValueError(f"x has shape {x.shape}, t has shape {t.shape}: they must match")
    dt = _time_step(t)
    x = _fill_missing(x)
    omega = _first_frequency(t, x)
    if not omega > 0 or t[-1] - t[0] < 2 * (2 * np.pi / omega):
        periods_held = (t[-1] - t[0]) * omega / (2 * np.pi) if omega > 0 else 0.0
        raise ValueError(f"record too short: it holds {periods_held:.2f} periods, at least two are needed")
    half = np.pi / omega

    # refine the frequency on the first periods, then walk from extreme to extreme
    j0 = int(np.argmax(np.abs(x - np.median(x))[(t >= t[0] + half) & (t <= t[0] + 3 * half)]))
    first = t[(t >= t[0] + half)][j0]
    times, amps, resid, count = [], [], [], []
    centre = first
    while True:
        fit = _window_fit(t, x, centre, omega, dt)
        if fit is None:
            break
        tk, ak, _c0, sk, nk = fit
        if times and np.sign(ak) == np.sign(amps[-1]):
            break  # lost the oscillation (in the noise)
        times.append(tk)
        amps.append(ak)
        resid.append(sk)
        count.append(nk)
        if len(times) >= 3:
            omega = np.pi / float(np.polyfit(np.arange(len(times)), times, 1)[0])
            half = np.pi / omega
        centre = tk + half
    times, amps = np.array(times), np.array(amps)
    if amps.size < 5:
        raise ValueError(
            f"record too short: {amps.size} extremes found, at least 5 (two periods) are needed"
        )
    noise = float(np.median(resid))
    sigma_amp = noise * np.sqrt(2.0 / np.median(count))
    # |A| of a fit centred on the extreme is biased up by the noise of the
    # quadrature coefficient B, by sigma_amp^2 / (2 a): remove that bias
    a = np.sqrt(np.maximum(amps**2 - sigma_amp**2, 0.0))
    # keep the extremes clearly above the noise
    clear = a > 10 * sigma_amp
    n_clear = int(np.argmin(clear)) if not clear.all() else a.size
    a, times, amps = a[:n_clear], times[:n_clear], amps[:n_clear]
    if a.size < 5:
        raise ValueError(f"record too short or too noisy: {a.size} extremes above the noise, at least 5 are needed")
    delta = np.log(a[:-2] / a[2:])
    if np.median(delta) <= 0 or a[-1] >= 0.99 * a[0]:
        raise ValueError(
            f"no decay: the amplitude goes from {a[0]:.4g} to {a[-1]:.4g} over the record (less than 1 % decrease)"
        )
    mean_amp = 0.5 * (a[:-2] + a[2:])
    kappa_i = delta / np.sqrt(4 * np.pi**2 + delta**2)

    powers = DECAY_MODELS[model]
    if kappa_i.size < len(powers) + 1:
        raise ValueError(
            f"record too short: {kappa_i.size} damping estimates for a {len(powers)}-term model {model!r}"
        )
    var = (sigma_amp**2 * (1 / a[:-2] ** 2 + 1 / a[2:] ** 2) + 1e-30) / (4 * np.pi**2)
    w = 1 / np.sqrt(var)
    design = np.column_stack([mean_amp**p for p in powers.values()])
    coef, *_ = np.linalg.lstsq(design * w[:, None], kappa_i * w, rcond=None)
    kappa_cycles = dict(zip(powers, (float(c) for c in coef)))

    damped = np.pi / float(np.polyfit(np.arange(times.size), times, 1)[0])
    kappa = _fit_envelope(times - times[0], a, sigma_amp, damped, powers, coef)
    periods = times[2:] - times[:-2]
    kappa_mean = float(np.average(kappa_i, weights=w**2))
    natural = damped / math.sqrt(1.0 - kappa_mean**2)
    return DecayAnalysis(
        natural_frequency=natural,
        damped_frequency=damped,
        kappa=kappa,
        kappa_cycles=kappa_cycles,
        model=model,
        noise=noise,
        peak_times=times,
        peaks=amps,
        periods=periods,
        mean_amplitudes=mean_amp,
        log_decrements=delta,
        kappa_per_cycle=kappa_i,
    )


def kappa_to_damping(
    kappa: dict[str, float], natural_frequency: float, restoring: float, mass: float = 0.0
) -> xr.Dataset:
    """Coefficients of the equation of motion from a decay analysis.

    With c known (geometry or a static test), the total inertia is
    m + a = c / omega_0^2, and the damping coefficients follow from
    kappa1 = b1 / (2 (m + a) omega_0), kappa2 = 4 b2 / (3 pi (m + a)) and
    kappa3 = 3 b3 omega_0 / (8 (m + a)).

    Parameters
    ----------
    kappa : dict
        ``kappa1`` and optionally ``kappa2``, ``kappa3``.
    natural_frequency : float
        omega_0 [rad/s].
    restoring : float
        Restoring coefficient c [N/m or N m/rad].
    mass : float
        Solid mass or inertia m [kg or kg m^2]; the added mass is the rest.

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``linear_damping`` b1, ``quadratic_damping`` b2,
        ``cubic_damping`` b3 (units per unit of the motion).
    """
    if not natural_frequency > 0:
        raise ValueError(f"natural_frequency must be positive, got {natural_frequency}")
    if not restoring > 0:
        raise ValueError(f"restoring must be positive, got {restoring}")
    inertia = restoring / natural_frequency**2
    b1 = 2 * kappa.get("kappa1", 0.0) * inertia * natural_frequency
    b2 = 3 * np.pi * kappa.get("kappa2", 0.0) * inertia / 4
    b3 = 8 * kappa.get("kappa3", 0.0) * inertia / (3 * natural_frequency)
    return xr.Dataset(
        {
            "added_mass": ((), inertia - mass, {"units": "kg or kg m^2", "long_name": "added mass (total inertia c / omega_0^2 minus the solid mass)"}),
            "linear_damping": ((), b1, {"units": "N s/m or N m s", "long_name": "linear damping b1"}),
            "quadratic_damping": ((), b2, {"units": "N s^2/m^2 or N m s^2", "long_name": "quadratic damping b2 (of x'|x'|)"}),
            "cubic_damping": ((), b3, {"units": "N s^3/m^3 or N m s^3", "long_name": "cubic damping b3 (of x'^3)"}),
        },
        attrs={"natural_frequency": natural_frequency},
    )


def static_stiffness(force: np.ndarray, displacement: np.ndarray) -> float:
    """Stiffness from a static test: least-squares slope of load against displacement.

    Parameters
    ----------
    force : array_like
        Static loads [N or N m].
    displacement : array_like
        Displacements (or rotations) [m or rad], at least two distinct values.

    Returns
    -------
    float
        Stiffness c [N/m or N m/rad].
    """
    f = np.asarray(force, dtype=float)
    z = np.asarray(displacement, dtype=float)
    if f.shape != z.shape or f.size < 2 or np.ptp(z) == 0:
        raise ValueError("static test needs at least two distinct displacements with a force each")
    return float(np.polyfit(z, f, 1)[0])


def forced_oscillation(
    t: np.ndarray,
    force: np.ndarray,
    motion: np.ndarray,
    omega: float,
    restoring: float | None = None,
    mass: float = 0.0,
    start: float | None = None,
) -> xr.Dataset:
    """In-phase and quadrature analysis of a forced oscillation test.

    Over a whole number of periods the record is fitted by least squares with
    c0 + A sin(omega t) + B cos(omega t), which for whole periods equals the
    Fourier integrals of the course text (4.1, orthogonality of sin and cos).
    With the complex ratio H = F / X of load and motion amplitudes,

        c - (m + a) omega^2 = Re H,   b omega = Im H.

    Parameters
    ----------
    t : array_like
        Time [s], uniform step.
    force : array_like
        Measured load [N or N m] of the influenced mode (the same mode as the
        motion for direct coefficients, another mode for coupling ones).
    motion : array_like
        Imposed motion [m or rad].
    omega : float
        Frequency of oscillation [rad/s].
    restoring : float, optional
        Stiffness c from geometry (rho g A_w, rho g S_y, rho g V GM_L) or from
        :func:`static_stiffness`.  Without it only the combination
        c - (m + a) omega^2 is returned (as ``in_phase``), not ``added_mass``.
    mass : float
        Solid mass or inertia m [kg, kg m, kg m^2] (zero for coupling terms
        without a mass coupling).
    start : float, optional
        Time [s] from which to analyse (skip a transient); default the first sample.

    Returns
    -------
    xarray.Dataset
        ``added_mass``, ``damping``, ``in_phase`` (Re H), ``quadrature``
        (Im H), ``force_amplitude``, ``force_phase`` (relative to the motion),
        ``motion_amplitude``; attrs ``periods`` (number analysed).
    """
    t = np.asarray(t, dtype=float)
    f = np.asarray(force, dtype=float)
    z = np.asarray(motion, dtype=float)
    if not (t.shape == f.shape == z.shape):
        raise ValueError(f"t, force and motion must have one shape, got {t.shape}, {f.shape}, {z.shape}")
    if not omega > 0:
        raise ValueError(f"omega must be positive, got {omega}")
    dt = _time_step(t)
    t0 = t[0] if start is None else float(start)
    period = 2 * np.pi / omega
    n = int(np.floor((t[-1] - t0 + 0.5 * dt) / period))
    if n < 2:
        raise ValueError(f"record too short: it holds {(t[-1] - t0) / period:.2f} periods from t = {t0}, at least 2 needed")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(z))):
        raise ValueError("force and motion must be finite (no missing samples in a forced oscillation record)")
    sel = (t >= t0 - 0.5 * dt) & (t < t0 + n * period - 0.5 * dt)
    ts = t[sel]
    basis = np.column_stack([np.ones_like(ts), np.sin(omega * ts), np.cos(omega * ts)])
    cf, *_ = np.linalg.lstsq(basis, f[sel], rcond=None)
    cz, *_ = np.linalg.lstsq(basis, z[sel], rcond=None)
    # complex amplitudes with y = Re{Y exp(i omega t)} = Yr cos - Yi sin
    F = cf[2] - 1j * cf[1]
    X = cz[2] - 1j * cz[1]
    if abs(X) == 0:
        raise ValueError("motion has no component at frequency omega")
    H = F / X
    data = {
        "in_phase": ((), H.real, {"units": "N/m or N m/rad", "long_name": "in-phase load per unit motion, c - (m + a) omega^2"}),
        "quadrature": ((), H.imag, {"units": "N/m or N m/rad", "long_name": "quadrature load per unit motion, b omega"}),
        "damping": ((), H.imag / omega, {"units": "N s/m or N m s", "long_name": "damping coefficient"}),
        "force_amplitude": ((), abs(F), {"units": "N or N m", "long_name": "load amplitude"}),
        "force_phase": ((), float(np.angle(H)), {"units": "rad", "long_name": "phase of the load relative to the motion"}),
        "motion_amplitude": ((), abs(X), {"units": "m or rad", "long_name": "motion amplitude"}),
    }
    if restoring is not None:
        data["added_mass"] = ((), (restoring - H.real) / omega**2 - mass, {"units": "kg, kg m or kg m^2", "long_name": "added mass"})
        data["restoring"] = ((), float(restoring), {"units": "N/m or N m/rad", "long_name": "restoring coefficient used"})
    return xr.Dataset(data, coords={"omega": ((), float(omega), {"units": "rad/s", "long_name": "frequency of oscillation"})}, attrs={"periods": n})


def simulate_decay(
    omega0: float,
    kappa1: float,
    kappa2: float = 0.0,
    kappa3: float = 0.0,
    x0: float = 1.0,
    duration: float | None = None,
    dt: float | None = None,
    noise: float = 0.0,
    offset: float = 0.0,
    drift: float = 0.0,
    seed: int | None = 0,
) -> xr.DataArray:
    """Simulate a free decay record of x'' + 2 kappa1 w0 x' + b2 x'|x'| + b3 x'^3 + w0^2 x = 0.

    The damping terms are chosen so that the equivalent linear kappa at
    amplitude a is kappa1 + kappa2 a + kappa3 a^2 (b2 = 3 pi kappa2 / 4,
    b3 = 8 kappa3 / (3 w0), per unit inertia).

    Parameters
    ----------
    omega0 : float
        Undamped natural frequency [rad/s].
    kappa1, kappa2, kappa3 : float
        Damping coefficients [-, 1/unit, 1/unit^2], non-negative.
    x0 : float
        Initial displacement [unit], released from rest.
    duration : float, optional
        Record length [s]; default 20 periods.
    dt : float, optional
        Sampling step [s]; default 1/100 period.
    noise : float
        Standard deviation of added white noise, as a fraction of x0 [-].
    offset : float
        Zero offset added to the record [unit].
    drift : float
        Linear drift added to the record [unit/s].
    seed : int, optional
        Seed of the noise generator.

    Returns
    -------
    xarray.DataArray
        ``motion`` against coordinate ``time`` [s].
    """
    from scipy.integrate import solve_ivp

    if not omega0 > 0:
        raise ValueError(f"omega0 must be positive, got {omega0}")
    for name, v in (("kappa1", kappa1), ("kappa2", kappa2), ("kappa3", kappa3), ("noise", noise)):
        if v < 0:
            raise ValueError(f"{name} must be non-negative, got {v}")
    period = 2 * np.pi / omega0
    duration = 20 * period if duration is None else float(duration)
    dt = period / 100 if dt is None else float(dt)
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    b2 = 3 * np.pi * kappa2 / 4
    b3 = 8 * kappa3 / (3 * omega0)

    def rhs(_t, y):
        x, v = y
        return [v, -2 * kappa1 * omega0 * v - b2 * v * abs(v) - b3 * v**3 - omega0**2 * x]

    sol = solve_ivp(rhs, (0.0, t[-1]), [x0, 0.0], t_eval=t, rtol=1e-10, atol=1e-12 * max(abs(x0), 1e-300), method="DOP853")
    x = sol.y[0] + offset + drift * t
    if noise:
        x = x + np.random.default_rng(seed).normal(0.0, noise * abs(x0), t.size)
    return xr.DataArray(
        x, coords={"time": ("time", t, {"units": "s", "long_name": "time"})}, dims="time", name="motion",
        attrs={"units": "unit of x0", "long_name": "simulated free decay", "omega0": omega0,
               "kappa1": kappa1, "kappa2": kappa2, "kappa3": kappa3},
    )


def simulate_forced(
    omega: float,
    amplitude: float,
    mass: float,
    added_mass: float,
    damping: float,
    restoring: float,
    periods: int = 10,
    samples_per_period: int = 100,
    phase: float = 0.0,
    noise: float = 0.0,
    seed: int | None = 0,
) -> xr.Dataset:
    """Simulate a forced oscillation test: imposed x = x_a sin(omega t + phase) and the load it needs.

    The load on the model is F = (m + a) x'' + b x' + c x (steady state of a
    linear system), so that :func:`forced_oscillation` should return a and b.

    Parameters
    ----------
    omega : float
        Frequency of oscillation [rad/s].
    amplitude : float
        Motion amplitude x_a [m or rad], positive.
    mass, added_mass, damping, restoring : float
        m, a, b, c of the model [SI].
    periods : int
        Number of periods simulated.
    samples_per_period : int
        Samples per period.
    phase : float
        Phase of the imposed motion at t = 0 [rad].
    noise : float
        Standard deviation of noise on the load, as a fraction of its amplitude [-].
    seed : int, optional
        Seed of the noise generator.

    Returns
    -------
    xarray.Dataset
        ``force`` and ``motion`` against ``time``.
    """
    if not amplitude > 0:
        raise ValueError(f"amplitude must be positive, got {amplitude}")
    if not omega > 0:
        raise ValueError(f"omega must be positive, got {omega}")
    dt = 2 * np.pi / omega / samples_per_period
    t = np.arange(periods * samples_per_period) * dt
    arg = omega * t + phase
    x = amplitude * np.sin(arg)
    v = amplitude * omega * np.cos(arg)
    acc = -amplitude * omega**2 * np.sin(arg)
    f = (mass + added_mass) * acc + damping * v + restoring * x
    if noise:
        fa = amplitude * np.hypot(restoring - (mass + added_mass) * omega**2, damping * omega)
        f = f + np.random.default_rng(seed).normal(0.0, noise * fa, t.size)
    time = ("time", t, {"units": "s", "long_name": "time"})
    return xr.Dataset(
        {"force": ("time", f, {"units": "N or N m", "long_name": "measured load"}),
         "motion": ("time", x, {"units": "m or rad", "long_name": "imposed motion"})},
        coords={"time": time},
        attrs={"omega": omega},
    )
