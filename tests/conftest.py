import sys
from pathlib import Path

# Test helpers (the exact-geometry oracle, the numpy law oracle) live beside the tests.
sys.path.insert(0, str(Path(__file__).parent))
