"""Late work: a deadline per assignment, a declared penalty policy, per-student extensions.

The policy file (``python -m course grade --late FILE``) is JSON::

    {"assignments": {
        "04-bezier-curves": {"deadline": "2026-10-02T23:59:00+00:00",
                             "policy": "percent-per-day", "percent": 10, "cap": 50,
                             "grace_minutes": 15}},
     "extensions": {"alice": {"04-bezier-curves": "2026-10-05T23:59:00+00:00"}}}

``policy`` is ``"none"`` (late work is shown, never penalised) or ``"percent-per-day"``:
``percent`` of the total for each day, or part of a day, after the deadline and its
grace period, at most ``cap`` percent in all (default 100: the total can reach 0). An
extension replaces the deadline for one student; the grace period still applies.
Times carry their time zone (ISO 8601); a submission's time is nbgrader's
``timestamp.txt`` beside the notebook when there is one, else the file's modification
time.
"""

import dataclasses
import datetime
import math
import os

__all__ = ["LatePolicy", "load_policies", "penalty", "submission_time"]

POLICIES = ("none", "percent-per-day")
DAY = 86400.0


@dataclasses.dataclass(frozen=True)
class LatePolicy:
    """One assignment's deadline and penalty."""

    deadline: datetime.datetime
    policy: str = "none"
    percent: float = 0.0
    cap: float = 100.0
    grace_minutes: float = 0.0

    def describe(self):
        """The policy in one line, as the reports show it."""
        grace = f", {self.grace_minutes:g} min grace" if self.grace_minutes else ""
        if self.policy == "none":
            return f"deadline {self.deadline.isoformat()}{grace}; no penalty"
        return (f"deadline {self.deadline.isoformat()}{grace}; {self.percent:g}% per day "
                f"late, at most {self.cap:g}%")


def _time(text, where):
    if not isinstance(text, str):
        raise ValueError(f"{where}: a time is an ISO 8601 string such as "
                         f"2026-10-02T23:59:00+00:00, not {type(text).__name__}")
    try:
        value = datetime.datetime.fromisoformat(text.strip().replace("Z", "+00:00"))
    except ValueError:
        raise ValueError(f"{where}: {text!r} is not an ISO 8601 time such as "
                         "2026-10-02T23:59:00+00:00") from None
    if value.tzinfo is None:
        raise ValueError(f"{where}: {text!r} has no time zone (add +00:00 or the "
                         "course's offset)")
    return value


def _number(spec, key, where, default, upper=None):
    value = spec.get(key, default)
    if not isinstance(value, (int, float)) or isinstance(value, bool) or value < 0 or \
            (upper is not None and value > upper):
        bound = f" and at most {upper}" if upper is not None else ""
        raise ValueError(f"{where}: {key!r} must be a number at least 0{bound}, "
                         f"not {value!r}")
    return float(value)


def load_policies(data):
    """Check the policy file's JSON; return ``(policies, extensions)``.

    ``policies`` maps an assignment to its :class:`LatePolicy`, ``extensions`` a student
    to ``{assignment: deadline}``.

    Raises
    ------
    ValueError
        Naming the assignment or student and the rule broken.
    """
    if not isinstance(data, dict) or not isinstance(data.get("assignments", {}), dict) \
            or not isinstance(data.get("extensions", {}), dict):
        raise ValueError('the late-work file must be {"assignments": {...}, '
                         '"extensions": {...}}')
    unknown = set(data) - {"assignments", "extensions"}
    if unknown:
        raise ValueError(f"the late-work file has unknown keys {sorted(unknown)}")
    policies = {}
    for name, spec in data.get("assignments", {}).items():
        where = f"assignment {name!r}"
        if not isinstance(spec, dict) or "deadline" not in spec:
            raise ValueError(f"{where}: give at least a \"deadline\"")
        kind = spec.get("policy", "none")
        if kind not in POLICIES:
            raise ValueError(f"{where}: policy must be one of {', '.join(POLICIES)}, "
                             f"not {kind!r}")
        percent = _number(spec, "percent", where, 0.0, 100)
        if kind == "percent-per-day" and percent == 0:
            raise ValueError(f"{where}: policy percent-per-day needs \"percent\" above 0")
        policies[name] = LatePolicy(_time(spec["deadline"], f"{where}: deadline"), kind,
                                    percent, _number(spec, "cap", where, 100.0, 100),
                                    _number(spec, "grace_minutes", where, 0.0))
    extensions = {}
    for student, granted in data.get("extensions", {}).items():
        if not isinstance(granted, dict):
            raise ValueError(f"extension of {student!r}: map assignment names to "
                             "deadlines")
        extensions[student] = {name: _time(when, f"extension of {student!r} for {name!r}")
                               for name, when in granted.items()}
    return policies, extensions


def penalty(submitted, policy, extension=None):
    """Seconds late and the percent taken off, for one submission.

    The days late are counted from the deadline (or the extension) plus the grace
    period, each part of a day as a whole day:
    ``percent_off = min(cap, percent * ceil(seconds_late / 86400))``.

    Returns
    -------
    (float, float)
        Seconds after the deadline (0 when on time; the grace period not subtracted),
        and the penalty in percent of the total.
    """
    deadline = extension or policy.deadline
    late = (submitted - deadline).total_seconds()
    if late <= 0:
        return 0.0, 0.0
    if policy.policy == "none":
        return late, 0.0
    counted = late - 60.0 * policy.grace_minutes
    if counted <= 0:
        return late, 0.0
    return late, min(policy.cap, policy.percent * math.ceil(counted / DAY))


def submission_time(path):
    """When a notebook was handed in (UTC): nbgrader's ``timestamp.txt`` there, or its mtime."""
    stamp = os.path.join(os.path.dirname(os.path.abspath(path)), "timestamp.txt")
    try:
        with open(stamp, encoding="utf-8") as stream:
            text = stream.read(200).strip()
    except OSError:
        text = ""
    if text:
        cleaned = text.replace(" UTC", "+00:00").replace(" ", "T", 1)
        try:
            value = datetime.datetime.fromisoformat(cleaned)
            if value.tzinfo is None:
                value = value.replace(tzinfo=datetime.timezone.utc)
            return value.astimezone(datetime.timezone.utc)
        except ValueError:
            pass
    return datetime.datetime.fromtimestamp(os.stat(path).st_mtime, datetime.timezone.utc)
