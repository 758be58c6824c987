"""The floor job tests what pyproject.toml promises: every declared minimum, pinned.

``constraints/floors.txt`` pins each lower bound of the run-time dependencies and of the
README's extras (``test`` and ``bench``); ``.ci/run floors`` installs under it and runs the
tests. This test fails when the two drift apart, so that raising a floor in one place
without the other cannot go unnoticed.
"""

import importlib.metadata
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
#: The extras that the README's test command installs.
README_EXTRAS = {"test", "bench"}

# A floor may come with a ceiling for a major version that is another program
# (jupyter-book 2 is not Jupyter Book 1): "name>=floor,<major".
_REQUIREMENT = re.compile(r"^\s*([A-Za-z0-9_.-]+)\s*>=\s*([0-9][0-9A-Za-z.]*)\s*"
                          r"(?:,\s*<\s*[0-9]+\s*)?(?:;(.*))?$")
_EXTRA = re.compile(r"""extra\s*==\s*["']([^"']+)["']""")


def _canonical(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def _requirements():
    """Requirement strings with their extra markers, read from pyproject.toml itself (the
    installed metadata may be older than the file) where ``tomllib`` exists (3.11+)."""
    try:
        import tomllib
    except ImportError:  # Python 3.10: the installed metadata says the same after install
        return importlib.metadata.requires("curves-course") or []
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    requirements = list(project["dependencies"])
    for extra, listed in project["optional-dependencies"].items():
        requirements += [f'{requirement}; extra == "{extra}"' for requirement in listed]
    return requirements


def declared_floors():
    """``{package: minimum}`` over the run-time dependencies and the README's extras."""
    floors = {}
    for requirement in _requirements():
        match = _REQUIREMENT.match(requirement)
        assert match, f"requirement without a >= lower bound: {requirement!r}"
        name, version, marker = match.groups()
        extra = _EXTRA.search(marker or "")
        if extra is None or extra.group(1) in README_EXTRAS:
            previous = floors.setdefault(_canonical(name), version)
            assert previous == version, f"{name} has two floors, {previous} and {version}"
    return floors


def pinned_floors(path=ROOT / "constraints" / "floors.txt"):
    pins = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, version = line.partition("==")
            assert version, f"{path.name}: {line!r} is not a pin (name==version)"
            pins[_canonical(name)] = version.strip()
    return pins


def _release(version):
    return tuple(int(part) for part in re.findall(r"\d+", version))


def test_every_declared_minimum_is_pinned_in_the_floor_constraints():
    declared, pinned = declared_floors(), pinned_floors()
    assert set(pinned) == set(declared), (
        f"only declared: {sorted(set(declared) - set(pinned))}; "
        f"only pinned: {sorted(set(pinned) - set(declared))}")
    for name, minimum in declared.items():
        # The pin may spell the same release more fully (>=1.12 is pinned as 1.12.0).
        padded = _release(minimum) + (0,) * (len(_release(pinned[name])) - len(_release(minimum)))
        assert padded == _release(pinned[name]), (
            f"{name}: declared >={minimum}, pinned {pinned[name]}")


def test_matplotlib_floor_is_the_release_the_explorers_need():
    # EllipseCollection.set_widths/set_heights/set_angles (the Apollonian explorer's
    # update) arrived in matplotlib 3.9.
    assert _release(declared_floors()["matplotlib"]) >= (3, 9)
