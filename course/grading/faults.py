"""Grader faults: failures of the grader's own machinery, which are never a student's mark.

A *grader fault* is anything that goes wrong for a reason that is not the student's
code: the cell runner or the answer collector cannot start (no ``course`` to import, a
broken Python), the sandbox cannot be made, the catalogue or an item's reference cannot
be loaded, or a grading worker is lost. When one happens ``python -m course grade``
stops with exit status 2 and a message naming the cause, and writes no gradebook, JSON,
CSV or database rows: a zero written there would look like the student's.

How the grader tells the two apart:

* the cell runner sends a frame before it runs the first cell, and the collector one
  (``{"ready": true}``) once it has imported ``course`` and before it reads any of the
  notebook's text, so either of them ending before its first frame is the grader's
  fault, with its stderr as the cause (:meth:`GraderFault.from_process`);
* an exception inside the grader itself (report status ``error``) is the grader's;
* the catalogue is loaded and every reference of the items to grade is computed before
  any notebook runs (:func:`check_catalogue`);
* a known-good notebook is graded first, in the same sandbox with the same limits
  (:mod:`course.grading.selfcheck`), and must earn every point.
"""

__all__ = ["FAULT_STATUSES", "GraderFault", "check_catalogue", "fault_message"]

#: Report statuses that mean the grader failed, not the student.
FAULT_STATUSES = ("fault", "error")


class GraderFault(Exception):
    """The grader's own machinery failed; the message names the cause."""

    @classmethod
    def from_process(cls, role, job, clean):
        """The fault of a grading process (``role``) that ended before it said anything.

        ``clean`` makes its stderr safe to print (``course.grading.grader.clean_text``).
        """
        status = job.proc.returncode if job.proc is not None else None
        tail = clean(job.stderr_text(wait=2.0).strip()[-400:], 400) or "no error output"
        return cls(f"{role} did not start (exit status {status}): {tail}")


def fault_message(reports):
    """The first grader fault among report dicts, as one line, or ``None``."""
    for data in reports:
        if data["status"] in FAULT_STATUSES:
            return f"{data['notebook']}: {data['message']}"
    return None


def check_catalogue(assignments=None):
    """Load the catalogue and compute every reference; raise :class:`GraderFault` if one fails.

    Parameters
    ----------
    assignments : iterable of str, optional
        The exercise notebooks to be graded (default: every exercise notebook).
    """
    from course.grading.registry import CatalogueError, items_for, notebook_names

    try:
        names = sorted(assignments) if assignments else notebook_names("exercise")
        items = [item for name in names for item in items_for(name)]
    except (CatalogueError, ImportError) as exc:
        raise GraderFault(f"the grader's items cannot be loaded: {exc}") from exc
    for name in names:
        if not items_for(name):
            raise GraderFault(f"--assignment {name!r}: no exercise notebook of that name "
                              "has items in the catalogue")
    for item in items:
        if not item.auto:
            continue
        try:
            item.expected  # noqa: B018 - computes and caches the reference here
        except Exception as exc:
            raise GraderFault(f"the reference of item {item.id!r} cannot be computed: "
                              f"{type(exc).__name__}: {exc}") from exc
    return items

