"""Benchmark of seaway.sections: 21 sections x 100 frequencies, all modes.

Targets (issue 4): Ursell-Tasai with 10-term mappings under 0.5 s (default
settings: 16 multipoles plus 3 tail functions);
Frank with 24 segments per half section under 2 s (its default: Richardson
extrapolation with the 12-segment result; the plain 24-segment figure is
printed as well).  Run from the repository
root: ``python benchmarks/bench_sections.py``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seaway import sections
from timing import best_of


@dataclass
class Mapping:
    scale: float
    coefficients: np.ndarray


def ship_like_sections(n: int = 21) -> list[Mapping]:
    """Ten-term mappings: the course text's container midship close fit (its table in 4.2), scaled along the ship."""
    midship = np.array([0.1632, -0.1245, -0.0107, 0.0030, -0.0029, 0.0015, 0.0020, 0.0000, -0.0015, 0.0006])
    shape = np.sin(np.linspace(0.15, np.pi - 0.15, n)) ** 0.5
    return [Mapping(12.3194 * s, midship * s) for s in shape]


def main() -> None:
    omega = np.linspace(0.2, 2.0, 100)
    secs = ship_like_sections()
    offsets = [sections.offsets_of(s, 24) for s in secs]
    t_ut = best_of(lambda: sections.coefficients_many(secs, omega, "ursell-tasai", n_multipoles=10))
    t_ut16 = best_of(lambda: sections.coefficients_many(secs, omega, "ursell-tasai"))
    t_ut32 = best_of(lambda: sections.coefficients_many(secs, omega, "ursell-tasai", n_multipoles=32))
    t_fr = best_of(lambda: sections.coefficients_many(offsets, omega, "frank"))
    t_frp = best_of(lambda: sections.coefficients_many(offsets, omega, "frank", richardson=False))
    mid = [secs[10]]
    t_acc = best_of(lambda: sections.coefficients_many(mid, omega, "frank", n_segments=192, extrapolation=3),
                    repeat=1)
    half_breadth = sections.offsets_of(mid[0], 24)[0][-1]
    omega8 = np.linspace(0.1, 2.2, 8) * np.sqrt(9.81 / half_breadth)      # the grid of the tests
    t_check = best_of(lambda: sections.coefficients_many(mid, omega8, "frank", n_segments=768, extrapolation=3),
                      repeat=1)
    print("21 sections x 100 frequencies, all modes")
    print(f"Ursell-Tasai, 10-term maps, 10 multipoles:       {t_ut:6.3f} s")
    print(f"Ursell-Tasai, 10-term maps, {sections.ursell_tasai.DEFAULT_MULTIPOLES} multipoles (default): "
          f"{t_ut16:6.3f} s (target 0.5 s)")
    print(f"Ursell-Tasai, 10-term maps, 32 multipoles (accuracy setting): {t_ut32:6.3f} s")
    print(f"Frank default, 24 + 12 segments (Richardson), lid: {t_fr:6.3f} s (target 2 s)")
    print(f"Frank, 24 segments, no extrapolation, lid:         {t_frp:6.3f} s")
    print(f"Frank accuracy setting (192/96/48/24 segments, 3 Richardson levels), one section x 100 "
          f"frequencies: {t_acc:6.3f} s")
    print(f"Frank energy-identity setting of the tests (768/384/192/96 segments, 3 levels, graded where the "
          f"lid is used), one section x 8 frequencies: {t_check:6.3f} s")


if __name__ == "__main__":
    main()
