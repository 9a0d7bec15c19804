"""Drive cfclient's own window (its MainUI, every tab) against one virtual drone; print a report.

    QT_QPA_PLATFORM=offscreen python3 cfclient_probe.py URI PARAM VALUE

Headless: the real GUI on Qt's offscreen platform (no display, no Xvfb).
Connects as the Connect button does (``MainUI.cf.open_link``), waits until
the Parameters tab's tree holds a value for every parameter, selects
``PARAM`` in that tree and sets ``VALUE`` with the tab's own value field and
Set button, as a user does, then collects what the Flight tab and the main
window logged. Prints one JSON line: parameter counts, values still empty,
the value the tab shows after the Set, the log blocks the client started
and any log error, and the battery and supervisor state the window shows.
Exit status 0 when it got that far, 1 with a line saying where it stopped.
"""

from __future__ import annotations

import json
import os
import sys
import time


def pump(app, seconds: float, until=None) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        app.processEvents()
        if until is not None and until():
            return True
        time.sleep(0.01)
    return until() if until is not None else True


def main() -> int:
    """Run the probe (see the module docstring)."""
    uri, param, value = sys.argv[1], sys.argv[2], sys.argv[3]
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PyQt6.QtCore import QItemSelectionModel, QModelIndex
    from PyQt6.QtWidgets import QApplication

    app = QApplication(["cfclient"])
    from cfclient.ui.main import MainUI

    window = MainUI()
    window.show()
    param_tab = next((t for t in window.loaded_tab_toolboxes.values()
                      if type(t).__name__ == "ParamTab"), None)
    if param_tab is None:
        print("stopped: no Parameters tab in cfclient's window")
        return 1
    errors: list[str] = []
    window.cf.connection_failed.add_callback(lambda u, m: errors.append(f"connect: {m}"))
    window.cf.open_link(uri)  # what the Connect button does

    def children():
        return [(g.name, c) for g in param_tab._model._nodes for c in g.children]

    if not pump(app, 60, lambda: window.cf.is_connected() and children()
                and all(c.value != "" for _, c in children())):
        empty = [f"{g}.{c.name}" for g, c in children() if c.value == ""]
        print(f"stopped: parameter values missing after 60 s ({len(empty)} empty; "
              f"errors {errors}): {empty[:10]}")
        return 1
    # Select the param in the tree and press Set, as a user does.
    group, name = param.split(".")
    proxy = param_tab.proxyModel
    model = param_tab._model
    row_g = next(i for i, g in enumerate(model._nodes) if g.name == group)
    row_c = next(i for i, c in enumerate(model._nodes[row_g].children) if c.name == name)
    index = proxy.mapFromSource(model.index(row_c, 0, model.index(row_g, 0, QModelIndex())))
    param_tab.paramTree.selectionModel().select(
        index, QItemSelectionModel.SelectionFlag.ClearAndSelect
        | QItemSelectionModel.SelectionFlag.Rows)
    param_tab.paramTree.setCurrentIndex(index)
    pump(app, 1.0)
    shown_before = param_tab.currentValue.text()
    param_tab.currentValue.setText(value)
    param_tab.setParamButton.click()
    node = model._nodes[row_g].children[row_c]
    pump(app, 10, lambda: abs(float(node.value) - float(value)) < 1e-6)
    pump(app, 3.0)  # let the Flight tab's and the window's log blocks run a while
    blocks = [{"name": b.name, "added": b.added, "started": b.started,
               "variables": [v.name for v in b.variables]}
              for b in window.cf.log.log_blocks]
    flight = next((t for t in window.loaded_tab_toolboxes.values()
                   if type(t).__name__ == "FlightTab"), None)
    report = {
        "param_count": len(children()),
        "toc_count": sum(len(v) for v in window.cf.param.toc.toc.values()),
        "empty": [f"{g}.{c.name}" for g, c in children() if c.value == ""],
        "shown_before": shown_before,
        "value_after_set": node.value,
        "cflib_value": window.cf.param.get_value(param),
        "log_blocks": blocks,
        "errors": errors,
        "battery_mv": window.batteryBar.value(),
        "volts_text": window._aff_volts.text(),
        "motor_m1": flight.actualM1.value() if flight is not None else None,
        "thrust_text": flight.estimateThrust.text() if flight is not None else None,
        "supervisor_bitfield": getattr(flight, "_supervisor_info_bitfield", None),
        "tabs": sorted(window.loaded_tab_toolboxes),
    }
    print(json.dumps(report))
    window.cf.close_link()
    pump(app, 0.5)
    os._exit(0)  # cfclient's own threads (zmq, scanner) do not stop on their own


if __name__ == "__main__":
    sys.exit(main())
