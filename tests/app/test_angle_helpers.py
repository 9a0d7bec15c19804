"""The angle helpers (src/pb_math.c) never turn NaN, inf or an out-of-domain angle into a
plausible angle: they answer NaN, and inside their domain they stay in range."""

from __future__ import annotations

import ctypes
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal.core import library_path

DOMAIN = 1e4  # PB_MATH_DOMAIN, rad
F = ctypes.c_float


@pytest.fixture(scope="module")
def lib():
    lib = ctypes.CDLL(str(library_path()))
    for name in ("pbWrapTwoPi", "pbWrapPi"):
        getattr(lib, name).restype = F
        getattr(lib, name).argtypes = [F]
    lib.pbAtan2.restype = F
    lib.pbAtan2.argtypes = [F, F]
    lib.pbSinCos.argtypes = [F, ctypes.POINTER(F), ctypes.POINTER(F)]
    lib.pbSinCos.restype = None
    return lib


def f32(x: float) -> float:
    return F(x).value


def sincos(lib, x: float) -> tuple[float, float]:
    s, c = F(), F()
    lib.pbSinCos(x, ctypes.byref(s), ctypes.byref(c))
    return s.value, c.value


floats = st.floats(width=32, allow_nan=True, allow_infinity=True)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, 1e4, -2.5e4, 3e38])
def test_that_every_helper_answers_nan_outside_its_domain(lib, bad):
    assert math.isnan(lib.pbWrapTwoPi(bad))
    assert math.isnan(lib.pbWrapPi(bad))
    assert all(math.isnan(v) for v in sincos(lib, bad))


@pytest.mark.parametrize("y, x", [(math.nan, 1.0), (1.0, math.nan), (math.nan, math.nan),
                                  (math.inf, 1.0), (0.0, -math.inf)])
def test_that_atan2_of_nan_or_inf_is_nan(lib, y, x):
    assert math.isnan(lib.pbAtan2(y, x))


@settings(max_examples=600, deadline=None)
@given(floats)
def test_that_a_wrapped_angle_is_nan_exactly_when_the_input_is_unusable(lib, x):
    x = f32(x)
    usable = math.isfinite(x) and abs(x) < DOMAIN
    w = lib.pbWrapTwoPi(x)
    p = lib.pbWrapPi(x)
    s, c = sincos(lib, x)
    if not usable:
        assert math.isnan(w) and math.isnan(s) and math.isnan(c)
        return
    assert 0.0 <= w < 2 * math.pi
    assert math.isclose(math.remainder(w - x, 2 * math.pi), 0.0, abs_tol=2e-3)
    if abs(x + math.pi) < DOMAIN:
        assert -math.pi - 1e-6 <= p < math.pi + 1e-6
    assert abs(s - math.sin(x)) < 1e-5 and abs(c - math.cos(x)) < 1e-5


@settings(max_examples=400, deadline=None)
@given(floats, floats)
def test_that_atan2_is_nan_exactly_for_unusable_inputs(lib, y, x):
    y, x = f32(y), f32(x)
    a = lib.pbAtan2(y, x)
    if not (math.isfinite(x) and math.isfinite(y)):
        assert math.isnan(a)
    elif x == 0.0 and y == 0.0:
        assert a == 0.0
    else:
        assert abs(math.remainder(a - math.atan2(y, x), 2 * math.pi)) < 1e-5
