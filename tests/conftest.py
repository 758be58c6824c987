"""Test-suite configuration shared by every test module."""

# The grader's adversarial notebooks are data for tests/test_grading_cli.py (an infinite
# loop, invalid JSON, ...), not notebooks for nbval to run.
collect_ignore_glob = ["grading_fixtures/*"]
