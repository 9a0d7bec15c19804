"""The paper's two missions, shipped in the package (byte for byte those of examples/).

``phasebal sim --paper circle|ellipse`` and ``phasebal demo`` load them from
here, so that neither command reaches into the other's module.
"""

from __future__ import annotations

import importlib.resources
from pathlib import Path

from ..mission import Mission, parse_mission

#: The paper's experiments by name, and their files in this package.
PAPER_MISSIONS = {"circle": "circle_paper.toml", "ellipse": "ellipse_paper.toml"}


def paper_mission(name: str) -> Mission:
    """The packaged paper mission ``name`` (a key of :data:`PAPER_MISSIONS`)."""
    resource = importlib.resources.files(__name__) / PAPER_MISSIONS[name]
    return parse_mission(resource.read_text(encoding="utf-8"), path=Path(str(resource)))
