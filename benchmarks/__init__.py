"""Benchmarks: the course's evaluators timed beside the libraries people would use instead.

Run from the repository root: ``python -m benchmarks [--quick] [--json FILE]``.
Each ``benchmarks/cases_*.py`` module defines ``cases(quick)`` returning a list of
:class:`benchmarks.harness.Case`.
"""
