"""Timing harness: medians of repeated runs after a warm-up, course and reference side by side."""

import dataclasses
import statistics
import time


@dataclasses.dataclass
class Case:
    """One benchmark case.

    Attributes
    ----------
    name : str
        What is timed, e.g. ``"B-spline order 4, 3D, 1000 ctrl, 1e6 params"``.
    course : callable
        ``course()`` runs the course's code once.
    reference : callable or None
        ``reference()`` runs the reference library on the same inputs; None when the case
        has an absolute target instead (``target_seconds``).
    reference_name : str
        The reference, as printed in the table.
    target : float or None
        The largest acceptable ratio course/reference.
    target_seconds : float or None
        An absolute target for the course's median, for cases without a reference.
    target_extra_seconds : float or None
        A target for course median minus reference median (e.g. import time).
    repeats : int
        Timed runs (after one warm-up run of each side).
    """

    name: str
    course: object
    reference: object = None
    reference_name: str = "-"
    target: float = None
    target_seconds: float = None
    target_extra_seconds: float = None
    repeats: int = 7
    note: str = ""


def power_of_ten(count):
    """Write a count as the table does: 10000 -> "1e4"."""
    return f"{count:.0e}".replace("e+0", "e").replace("e+", "e")


def median_time(function, repeats):
    """Run ``function`` once to warm up, then ``repeats`` times; return the median seconds."""
    function()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def run_case(case):
    """Time one case; return a dict row for the table."""
    course_s = median_time(case.course, case.repeats)
    reference_s = median_time(case.reference, case.repeats) if case.reference else None
    ratio = course_s / reference_s if reference_s else None
    if case.target is not None and ratio is not None:
        met, target, kind = ratio <= case.target, case.target, "ratio"
    elif case.target_extra_seconds is not None and reference_s is not None:
        met = course_s - reference_s <= case.target_extra_seconds
        target, kind = case.target_extra_seconds, "extra seconds"
    elif case.target_seconds is not None:
        met, target, kind = course_s <= case.target_seconds, case.target_seconds, "seconds"
    else:
        met, target, kind = None, None, "-"
    return {
        "case": case.name,
        "course_s": course_s,
        "reference": case.reference_name,
        "reference_s": reference_s,
        "ratio": ratio,
        "target": target,
        "target_kind": kind,
        "met": met,
        "note": case.note,
    }
