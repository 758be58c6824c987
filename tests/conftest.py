"""Test-suite configuration shared by every test module."""

# The grader's adversarial notebooks are data for tests/test_grading_cli.py (an infinite
# loop, invalid JSON, ...), not notebooks for nbval to run.
collect_ignore_glob = ["grading_fixtures/*"]


def _one_example_database_per_hypothesis_version():
    """CI runs the suite with today's Hypothesis and then, in the same checkout, with the
    floor version (6.80): examples that one version saved in ``.hypothesis/`` and the other
    replayed failed the old version's ``data_too_large`` health check on three B-spline
    tests. Each version keeps its own examples."""
    try:
        import hypothesis
        from hypothesis.database import DirectoryBasedExampleDatabase
    except ImportError:  # the test extra not installed: the property tests skip anyway
        return

    folder = f".hypothesis/examples-{hypothesis.__version__}"
    hypothesis.settings.register_profile(
        "course", database=DirectoryBasedExampleDatabase(folder))
    hypothesis.settings.load_profile("course")


_one_example_database_per_hypothesis_version()
