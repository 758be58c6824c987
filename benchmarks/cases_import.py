"""``import course`` must cost little more than ``import numpy``: heavy imports are lazy."""

import subprocess
import sys

from benchmarks.harness import Case


def _python(code):
    def run():
        subprocess.run([sys.executable, "-c", code], check=True)

    return run


def cases(quick):
    """The import-time case: ``python -c "import course"`` against ``import numpy``."""
    return [
        Case(
            name='python -c "import course"',
            course=_python("import course"),
            reference=_python("import numpy"),
            reference_name='python -c "import numpy"',
            target_extra_seconds=0.15,
            repeats=5 if quick else 11,
        )
    ]
