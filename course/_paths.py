"""Where the course's files are: the one definition of the repository root."""

import pathlib

#: The repository root (holds notebooks/, solutions/, exercises/, build/) for an editable
#: install: the folder above the ``course`` package.
ROOT = pathlib.Path(__file__).resolve().parent.parent
