"""The live view renders one row per drone, with missing values as '-'."""

import math

from phasebal.flight.live import DroneRow, render
from rich.console import Console


def test_that_the_live_table_shows_every_drone():
    rows = [DroneRow("cf1", "RUN", 4.05, 0.12, 2.09, 100.0, 0.01, "none"),
            DroneRow("cf2", "LOST", math.nan, math.nan, math.nan, 0.0, math.nan, "none")]
    console = Console(record=True, width=120)
    console.print(render("run", 12.3, rows, "gap error 0.010 rad"))
    text = console.export_text()
    assert "cf1" in text and "RUN" in text and "4.05" in text and "2.090" in text
    assert "LOST" in text and "gap error 0.010 rad" in text
