"""``python -m phasebal``: the ``phasebal`` command."""

from .cli import app

app(prog_name="phasebal")
