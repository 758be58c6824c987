"""``grade``'s flags for a whole course: ``--db``, ``--marker``, ``--late``, ``--cluster``.

:func:`add_arguments` adds them to ``python -m course grade``'s parser; the rest of this
module runs them: the gradebook database (:mod:`course.grading.db`), late work
(:mod:`course.grading.late`) and a Dask cluster (:mod:`course.grading.cluster`).
"""

__all__ = ["add_arguments"]


def add_arguments(parser):
    """Add the course-scale flags to ``python -m course grade``'s parser."""
    parser.add_argument("--db", metavar="FILE",
                        help="record the run in a gradebook database (SQLite): "
                             "submissions, item grades, hand marks, what changed and why")
    parser.add_argument("--marker", metavar="NAME",
                        help="who gave the --manual marks (default: the login name)")
    parser.add_argument("--late", metavar="FILE",
                        help="JSON with each assignment's deadline and late-work policy, "
                             "and per-student extensions (needs --db)")
    parser.add_argument("--cluster", metavar="ADDRESS",
                        help="grade on a Dask distributed cluster (tcp://host:8786), or "
                             "local:N for N worker processes on this machine")
