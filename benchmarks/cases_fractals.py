"""Fractal cases: ``mandelbrot`` against a plain C escape-time loop, and absolute targets.

The C reference (``benchmarks/mandelbrot_ref.c``) is compiled at benchmark time with
``gcc -O2`` into a temporary directory and called through ctypes on the same pixel
coordinates. Before timing, the course's counts are checked against it: at least 99.9 % of
the overview's pixels must be equal (rounding hardly matters there), and at least 99 % of
the zoomed views' samples within one band of the C loop's count (deep in a zoom the two
roundings of a chaotic orbit may end at different counts; ``tests/test_fractals_oracle.py``
shows on 300 samples per view that the course agrees with a 50-digit oracle at least as
often as the C loop). The fraction is printed in the case's note.
"""

import ctypes
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from benchmarks.harness import Case
from course import fractals
from course.fractals._orbits import escape_counts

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


#: Least fraction of the overview's pixels equal to the C loop's counts.
OVERVIEW_EQUAL = 0.999
#: Least fraction of a zoomed view's samples within one band of the C loop's count.
ZOOMED_NEAR = 0.99


def check_agreement(agree, least, what):
    """The fraction of True in ``agree``; AssertionError if it is below ``least``."""
    fraction = float(np.mean(agree))
    if fraction < least:
        raise AssertionError(f"mandelbrot: only {fraction:.4%} {what} (at least {least:.1%} "
                             f"expected)")
    return fraction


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
        equal = check_agreement(ours == theirs, OVERVIEW_EQUAL, "pixels equal to the C loop's")
        reference = lambda: c_mandelbrot(lib, x, y, window["max_iter"])  # noqa: E731
        reference_name, note = "C loop, gcc -O2", f"{equal:.4%} of the pixels equal to C"
    n_fern = 10_000 if quick else 1_000_000
    return zoomed_cases(quick, lib) + [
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


#: The Seahorse valley, where the issue measured the specks of a fixed max_iter.
SEAHORSE = (-0.745, 0.113)


def zoomed_cases(quick, lib):
    """The Mandelbrot explorer's updates at zoom 4000 and 1e5 (issue 14), and per sample.

    * ``explorer update``: one change of view of the explorer as a student makes it
      (compute at 2 x 2 samples per pixel with the zoom's ``max_iter``, recolour, render
      the PNG the inline back-end sends); target 1 s.
    * ``explorer redraw``: the colour and PNG part of that update alone (the counts kept).
    * ``per sample``: the same samples through ``mandelbrot`` (smooth, R = 256, 2 x 2) against
      the C loop on the very same sample grid and ``max_iter`` (integer counts, R = 2: the
      C loop does less per step); ratio target 1, the issue's "per sample, still no slower
      than the C reference". The harness times wall clock; both use one thread (the
      default ``course.fractals._orbits.WORKERS = 1``).
    """
    from course.fractals.escape_time import zoom_max_iter
    from course.widgets.fractals import MandelbrotExplorer

    width, height = (110, 90) if quick else (440, 360)
    found = []
    for zoom in (4000.0, 1e5):
        explorer = MandelbrotExplorer(center=SEAHORSE, zoom=zoom, width=width, height=height,
                                      backend="inline")
        max_iter = explorer.max_iter.value

        def update(explorer=explorer):
            explorer._refresh()
        found.append(Case(name=f"Mandelbrot explorer update, zoom {zoom:g}, {width}x{height} "
                               f"x 2x2 samples, max_iter {max_iter}",
                          course=update, target_seconds=1.0, repeats=5))
        if zoom == 4000.0:
            def redraw(explorer=explorer):
                xlim, ylim = explorer.window()
                explorer.artists.image.update(explorer.counts, xlim=xlim, ylim=ylim,
                                              max_iter=explorer.max_iter.value)
                explorer.redraw()
            found.append(Case(name=f"Mandelbrot explorer redraw only (colour + PNG), zoom "
                                   f"{zoom:g}", course=redraw, repeats=5,
                              note="the colour and PNG part of the update above"))
        xlim, ylim = explorer.window()
        x, y = fractals.pixel_coordinates(xlim, ylim, width, height)
        step_x, step_y = x[1] - x[0], y[1] - y[0]
        offsets = (np.arange(2) + 0.5) / 2 - 0.5
        xs = (x[:, None] + offsets * step_x).ravel()
        ys = (y[:, None] + offsets * step_y).ravel()
        ours = lambda xl=xlim, yl=ylim, m=max_iter: fractals.mandelbrot(  # noqa: E731
            xl, yl, width, height, max_iter=m, smooth=True, supersample=2)
        if lib is None:
            found.append(Case(name=f"mandelbrot per sample, zoom {zoom:g}", course=ours,
                              target_seconds=1.0, note="C reference not built"))
        else:
            theirs = lambda xs=xs, ys=ys, m=max_iter: c_mandelbrot(lib, xs, ys, m)  # noqa: E731
            # The same samples, integer counts at R = 2 (the C loop's), one band apart at most.
            counts = escape_counts(xs, ys, max_iter, False, 2.0)
            near = check_agreement(np.abs(counts - theirs().ravel()) <= 1, ZOOMED_NEAR,
                                   "samples within one band of the C loop's count")
            found.append(Case(name=f"mandelbrot per sample, zoom {zoom:g}, {xs.size}x{ys.size} "
                                   f"samples, max_iter {max_iter}, smooth R=256",
                              course=ours, reference=theirs, reference_name="C loop, gcc -O2",
                              target=1.0, repeats=3,
                              note=f"{zoom_max_iter(zoom)} iterations from zoom_max_iter; "
                                   f"{near:.2%} of the samples within one band of C"))
        explorer.close()
    return found
