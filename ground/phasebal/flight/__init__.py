"""The ground station: fly a mission with Crazyflies running app_phasebal, over cflib.

Data flow, one module each:

- :mod:`.config` - the flight plan: the drones' limits and the ground's own values;
- :mod:`.preflight` - swarm (mission or crazyflies.yaml), MoCap, geometry, battery checks;
- :mod:`.link` - one drone over cflib: connect (``Swarm``), version, params, upload, commands;
- :mod:`.streams` - MoCap poses up (``send_extpose``), heartbeats;
- :mod:`.telemetry_log` - the app's log group and the estimate into telemetry.csv;
- :mod:`.sequencer` - the flight itself, landing everyone on any failure;
- :mod:`.live` - the rich terminal view; :mod:`.report` - ``phasebal report``;
- :mod:`.flash` - bootloader and emergency stop; :mod:`.cli` - the commands.

docs/GROUND.md describes the commands and the run directory.
"""
