"""Run a cflib script or module unmodified, with its hard-coded URIs sent to virtual drones.

    PHASEBAL_URI_MAP='{"radio://0/20/2M/E7E7E7E701": "udp://127.0.0.1:19850", ...}' \\
        python3 cflib_uri_wrapper.py SCRIPT.py [ARGS...]
    PHASEBAL_URI_MAP=... python3 cflib_uri_wrapper.py -m MODULE [ARGS...]

cflib's examples take their URI from ``CFLIB_URI``; a few (``sbs_swarm.py``,
cflib's ``sys_test/``) name their drones' radio or USB URIs in the code. This
wrapper leaves the code as it is and changes only where the link goes:
``cflib.crtp.get_link_driver`` gets the mapped URI (the Crazyflie object keeps
the one the script named, so everything keyed by it still matches). With
``PHASEBAL_POWER_SWITCH=none`` cflib's ``PowerSwitch`` does nothing (and says
so) instead of failing: a virtual drone has no nRF to power-cycle it. Nothing
else is patched.
"""

from __future__ import annotations

import json
import os
import runpy
import sys


def install(uri_map: dict[str, str]) -> None:
    """Send links to the URIs of ``uri_map`` to their mapped URIs instead."""
    import cflib.crtp

    original = cflib.crtp.get_link_driver

    def get_link_driver(uri, *args, **kwargs):
        base = uri.partition("?")[0]  # e.g. PowerSwitch's ?safelink=0&...
        if base not in uri_map:
            return original(uri, *args, **kwargs)
        link = original(uri_map[base], *args, **kwargs)
        if link is not None:
            link.uri = uri  # the link answers to the name the script gave it
        return link

    cflib.crtp.get_link_driver = get_link_driver


def disable_power_switch() -> None:
    """cflib's PowerSwitch cannot reach a virtual drone (no nRF): make it say so and do nothing.

    Used for cflib's swarm test rig, whose every test first power-cycles the
    drones; the virtual drones are fresh when the server starts instead.
    """
    from cflib.utils import power_switch

    def skip(self, *args, **kwargs):
        print(f"(no power switch on the virtual drone {self.uri}: not power-cycled)")

    for name in ("stm_power_down", "stm_power_up", "stm_power_cycle", "platform_power_down"):
        setattr(power_switch.PowerSwitch, name, skip)
    power_switch.PowerSwitch.__init__ = lambda self, uri: setattr(self, "uri", uri)


def main() -> None:
    """Install the map from PHASEBAL_URI_MAP, then run the script or module as __main__."""
    install(json.loads(os.environ.get("PHASEBAL_URI_MAP", "{}")))
    if os.environ.get("PHASEBAL_POWER_SWITCH") == "none":
        disable_power_switch()
    args = sys.argv[1:]
    if args[:1] == ["-m"]:
        sys.argv = [args[1]] + args[2:]
        sys.path.insert(0, os.getcwd())  # as `python -m` does
        runpy.run_module(args[1], run_name="__main__", alter_sys=True)
    else:
        sys.argv = args
        sys.path.insert(0, os.path.dirname(os.path.abspath(args[0])))
        runpy.run_path(args[0], run_name="__main__")


if __name__ == "__main__":
    main()
