"""phasebal: phase-balanced Crazyflie formations on closed curves.

The control law exists once, in C (firmware/app_phasebal/src); this package
loads it through ctypes (:mod:`phasebal.core`), simulates swarms with it,
and runs missions from the ground.
"""

__version__ = "0.1.0"
#: The crazyflie-firmware release tag whose API the app was built and checked against.
FIRMWARE_TAG = "2026.08"
