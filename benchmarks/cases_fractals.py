"""Fractal cases: ``mandelbrot`` against a plain C escape-time loop, and absolute targets.

The C reference (``benchmarks/mandelbrot_ref.c``) is compiled at benchmark time with
``gcc -O2`` into a temporary directory and called through ctypes on the same pixel
coordinates; before timing, its counts are checked equal to the course's pixel for pixel.
"""

import ctypes
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from benchmarks.harness import Case
from course import fractals

C_SOURCE = Path(__file__).with_name("mandelbrot_ref.c")
#: -O2 as the issue asks; -ffp-contract=off so that gcc never fuses x*y + c into one FMA
#: rounding (it would on CPUs with FMA), which would make the counts differ from IEEE NumPy.
GCC_FLAGS = ["-O2", "-ffp-contract=off", "-shared", "-fPIC"]

_built = {}


def load_reference():
    """Compile the C reference once per process; return the ctypes library, or None."""
    if "lib" not in _built:
        gcc = shutil.which("gcc")
        if gcc is None:
            _built["lib"] = None
        else:
            directory = tempfile.mkdtemp(prefix="mandelbrot_ref_")
            target = str(Path(directory) / "libmandelbrot_ref.so")
            subprocess.run([gcc, *GCC_FLAGS, str(C_SOURCE), "-o", target], check=True)
            lib = ctypes.CDLL(target)
            double_p = ctypes.POINTER(ctypes.c_double)
            lib.mandelbrot_counts.argtypes = [double_p, ctypes.c_int, double_p, ctypes.c_int,
                                              ctypes.c_int, ctypes.POINTER(ctypes.c_int32)]
            lib.mandelbrot_counts.restype = None
            _built["lib"] = lib
    return _built["lib"]


def c_mandelbrot(lib, x, y, max_iter):
    """Counts from the C loop for pixel coordinates ``x`` (columns) and ``y`` (rows)."""
    x = np.ascontiguousarray(x, dtype=np.float64)
    y = np.ascontiguousarray(y, dtype=np.float64)
    out = np.empty((y.size, x.size), dtype=np.int32)
    double_p = ctypes.POINTER(ctypes.c_double)
    lib.mandelbrot_counts(x.ctypes.data_as(double_p), x.size, y.ctypes.data_as(double_p),
                          y.size, max_iter, out.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)))
    return out


def cases(quick):
    size = 100 if quick else 1000
    window = dict(xlim=(-2.0, 0.6), ylim=(-1.3, 1.3), width=size, height=size, max_iter=256)
    lib = load_reference()
    if lib is None:
        reference, reference_name, note = None, "gcc not found", "C reference not built"
    else:
        x, y = fractals.pixel_coordinates(window["xlim"], window["ylim"], size, size)
        ours = fractals.mandelbrot(**window)
        theirs = c_mandelbrot(lib, x, y, window["max_iter"])
        differ = int(np.count_nonzero(ours != theirs))
        if differ:
            raise AssertionError(f"mandelbrot differs from the C reference on {differ} pixels")
        reference = lambda: c_mandelbrot(lib, x, y, window["max_iter"])  # noqa: E731
        reference_name, note = "C loop, gcc -O2", "equal to C pixel for pixel"
    n_fern = 10_000 if quick else 1_000_000
    return [
        Case(
            name=f"mandelbrot {size}x{size}, max_iter 256",
            course=lambda: fractals.mandelbrot(**window),
            reference=reference,
            reference_name=reference_name,
            target=2.0,
            note=note,
        ),
        Case(
            name="koch_curve(8), 65,537 points",
            course=lambda: fractals.koch_curve(8),
            target_seconds=0.02,
        ),
        Case(
            name=f"barnsley_fern({n_fern:,})",
            course=lambda: fractals.barnsley_fern(n_fern, seed=0),
            target_seconds=1.0,
            repeats=5,
        ),
    ]
