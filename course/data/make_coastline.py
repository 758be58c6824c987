"""Generate ``coastline.csv``: a synthetic, digitised-looking stretch of coast (public domain).

Run ``python course/data/make_coastline.py`` from the repository root to rebuild the file;
the seed is fixed, so the output is the same every time. Nothing here is read from a map:
the shape is a smooth bay with a headland plus a sum of sines whose amplitudes fall off like
a fractal coastline's (each octave 2^-0.7 of the one before), sampled at uneven spacing as
if a person had clicked along it, and rounded to three decimals like a digitiser's output.
"""

import pathlib

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent


def coastline(count=240, seed=2026):
    """Return at most ``count`` points, shape ``(m, 2)``, of the synthetic coastline (km)."""
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0.0, 1.0, count))
    t[0], t[-1] = 0.0, 1.0
    x = 10.0 * t + 0.6 * np.sin(2 * np.pi * t)
    y = 2.0 * np.sin(np.pi * t) - 1.6 * np.exp(-((t - 0.62) / 0.07) ** 2)
    for octave in range(1, 7):
        amplitude = 0.35 * 2.0 ** (-0.7 * octave)
        phase = rng.uniform(0, 2 * np.pi)
        y += amplitude * np.sin(2 * np.pi * 2.0 ** octave * t + phase)
    points = np.round(np.column_stack([x, y]), 3)
    repeated = np.all(points[1:] == points[:-1], axis=1)  # clicks that rounded together
    return points[np.r_[True, ~repeated]]


def main():
    header = ("synthetic coastline for lesson 11 (generated, public domain): "
              "python course/data/make_coastline.py; seed 2026; columns x,y in km")
    np.savetxt(HERE / "coastline.csv", coastline(), delimiter=",", fmt="%.3f",
               header=header + "\nx,y")


if __name__ == "__main__":
    main()
