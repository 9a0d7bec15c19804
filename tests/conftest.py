import signal
import sys
from pathlib import Path

# Test helpers (the exact-geometry oracle, the numpy law oracle) live beside the tests.
sys.path.insert(0, str(Path(__file__).parent))

# A suite started in the background by a non-interactive shell (nohup, `cmd &`) inherits SIGINT
# ignored, and so would every phasebal process the tests start: the Ctrl-C tests would then wait
# for an exit that never comes. Python resets a handled signal to its default in a child it
# starts, so handling SIGINT here gives the children the Ctrl-C a user's terminal gives them.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)
