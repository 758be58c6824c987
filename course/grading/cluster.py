"""``grade --cluster ADDRESS``: each notebook graded on a Dask distributed worker.

``ADDRESS`` is a scheduler (``tcp://host:8786``) or ``local:N``, which starts a
:class:`distributed.LocalCluster` of N worker processes on this machine, one thread
each (grading is CPU-bound and each notebook starts its own processes), and closes it
when the run ends, whatever happens.

Each task carries the notebook's bytes, the instructor's marks and the run's
:class:`~course.grading.grader.GradingOptions`; the worker writes the bytes to a private
folder of its own, under the file's own name, and grades them with
:func:`~course.grading.grader.grade_notebook`: the same runner, collector, sandbox and
limits as a local run, so the reports are the same (only ``elapsed`` differs). The
reports come back to this process, which alone writes the gradebook.

Before any notebook, every worker checks itself (:func:`worker_check`): it runs the same
``course`` version with the same catalogue (a digest of every item's fingerprint) and
grades the known-good notebook (:mod:`course.grading.selfcheck`) with the run's
options. A worker that fails is a grader fault, and so is a notebook whose worker was
lost more often than the scheduler's ``allowed-failures`` (default 3): before that,
Dask runs the lost worker's notebooks again on another worker, so nobody is zeroed.
"""

import os
import pathlib
import shutil
import tempfile

from course.grading.faults import GraderFault

__all__ = ["catalogue_digest", "grade_on_cluster", "grade_task", "parse_address",
           "worker_check"]


def parse_address(address):
    """``(None, n)`` for ``local:N``, else ``(address, None)``; ValueError when malformed."""
    if address.startswith("local:"):
        count = address[len("local:"):]
        if not count.isdigit() or int(count) < 1:
            raise ValueError(f"--cluster {address!r}: local:N needs a worker count N of "
                             "at least 1")
        return None, int(count)
    if "://" not in address and ":" not in address:
        raise ValueError(f"--cluster {address!r}: give a scheduler address such as "
                         "tcp://host:8786, or local:N")
    return address, None


def catalogue_digest():
    """A hash of every item's fingerprint: equal on two machines that grade alike."""
    import hashlib

    from course.grading.db import fingerprint
    from course.grading.registry import all_items

    text = "\n".join(f"{item.id} {fingerprint(item)}" for item in all_items())
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _catalogues(entries):
    from course.grading.registry import EXTRA_CATALOGUES

    if entries:
        os.environ[EXTRA_CATALOGUES] = entries
    else:
        os.environ.pop(EXTRA_CATALOGUES, None)


def worker_check(options, version, digest, entries):
    """Run on each worker: ``None`` when it grades as this process does, else why not."""
    import course
    from course.grading.selfcheck import self_check

    _catalogues(entries)
    if course.__version__ != version:
        return f"it runs course {course.__version__}, not {version}"
    try:
        mine = catalogue_digest()
    except Exception as exc:
        return f"its catalogue cannot be loaded: {type(exc).__name__}: {exc}"
    if mine != digest:
        return "its catalogue differs from this one (another course checkout?)"
    try:
        self_check(options)
    except GraderFault as exc:
        return str(exc)
    return None


def grade_task(name, content, manual, assignment, options, entries):
    """Grade one notebook's bytes on a worker; return the report dict under its own name."""
    from course.grading.grader import grade_notebook

    _catalogues(entries)
    folder = tempfile.mkdtemp(prefix="course-cluster-")
    try:
        path = pathlib.Path(folder) / pathlib.Path(name).name
        path.write_bytes(content)
        report = grade_notebook(path, manual=manual, assignment=assignment,
                                options=options).as_dict()
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    report["notebook"] = name
    return report


def _local_report(task):
    from course.grading.grader import grade_notebook

    path, manual, assignment, options = task
    return grade_notebook(path, manual=manual, assignment=assignment,
                          options=options).as_dict()


def grade_on_cluster(tasks, address, progress=None):
    """Grade ``tasks`` (the CLI's ``(path, manual, assignment, options)``) on a cluster.

    Returns the report dicts in the order of ``tasks``.

    Raises
    ------
    GraderFault
        A worker failed its check, or a notebook's worker was lost too often.
    ValueError
        A malformed ``address``.
    """
    import logging
    import sys

    import course
    from course.grading.registry import EXTRA_CATALOGUES

    remote, count = parse_address(address)
    try:
        from distributed import Client, LocalCluster, as_completed
        from distributed.scheduler import KilledWorker
    except ImportError as exc:
        raise GraderFault("--cluster needs Dask distributed: python -m pip install -e "
                          "\".[cluster]\"") from exc
    entries = os.environ.get(EXTRA_CATALOGUES, "")
    options = tasks[0][3]
    results = [None] * len(tasks)
    payloads = {}
    for index, (path, manual, assignment, task_options) in enumerate(tasks):
        try:
            too_big = os.path.getsize(path) > task_options.max_bytes
            content = None if too_big else pathlib.Path(path).read_bytes()
        except OSError:
            content = None
        if content is None:  # refused or unreadable: said here, as the local run says it
            results[index] = _local_report(tasks[index])
        else:
            payloads[index] = (path, content, manual, assignment, task_options, entries)
    cluster = client = None
    try:
        if remote is None:
            cluster = LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            client = Client(cluster)
        else:
            client = Client(remote, timeout=60)
        try:
            checks = client.run(worker_check, options, course.__version__,
                                catalogue_digest(), entries)
        except OSError as exc:  # distributed's CommClosedError: a worker went away
            raise GraderFault(f"a worker was lost while it checked itself: {exc}") from exc
        if not checks:
            raise GraderFault(f"--cluster {address}: the cluster has no workers")
        for worker, problem in sorted(checks.items()):
            if problem:
                raise GraderFault(f"worker {worker} failed its check: {problem}")
        futures = {client.submit(grade_task, *payload, pure=False): index
                   for index, payload in payloads.items()}
        done = len(tasks) - len(payloads)
        for future in as_completed(futures):
            index = futures[future]
            try:
                results[index] = future.result()
            except KilledWorker as exc:
                raise GraderFault(f"{tasks[index][0]}: its worker was lost on every try "
                                  f"({exc})") from exc
            except Exception as exc:
                raise GraderFault(f"{tasks[index][0]}: the grading task failed on the "
                                  f"cluster: {type(exc).__name__}: {exc}") from exc
            done += 1
            if progress is not None:
                progress(done, len(tasks), results[index], sys.stderr)
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    return results
