"""`Strut.simulate` takes what NumPy users pass: lists, tuples, scalars for the currents, any
numeric dtype, non-contiguous views; it refuses only what is really wrong (wrong lengths, NaN,
2-D arrays, booleans) with a HydrostrutError that names the argument."""

import math

import numpy as np
import pytest

import hydrostrut


def sine(n=501, dt=1e-3, f=1.5, a=0.04):
    t = np.arange(n) * dt
    w = 2 * math.pi * f
    return t, -a * np.sin(w * t), -a * w * np.cos(w * t)


@pytest.fixture(scope="module")
def strut():
    return hydrostrut.Strut()


@pytest.fixture(scope="module")
def reference(strut):
    t, x, v = sine()
    return strut.simulate(t, x, np.full_like(t, 0.6), velocity_m_s=v)["force_n"]


def test_lists_and_tuples(strut, reference):
    t, x, v = sine()
    r = strut.simulate(list(t), tuple(x), [0.6] * len(t), velocity_m_s=list(v))
    assert np.array_equal(r["force_n"], reference)


def test_a_scalar_current_is_broadcast(strut, reference):
    t, x, v = sine()
    for current in (0.6, np.float64(0.6), np.array(0.6)):
        r = strut.simulate(t, x, current, velocity_m_s=v)
        assert np.array_equal(r["force_n"], reference), type(current)


def test_any_numeric_dtype(strut):
    # integer times in ms-free units: seconds 0, 1, 2 ... with an integer current column
    t = np.arange(0, 201, dtype=np.int64) * 1  # 1 s steps, quasi-static
    x = (-(np.arange(201) % 50) * 1e-4).astype(np.float32)
    r = strut.simulate(t, x, np.zeros(201, dtype=np.int32))
    expected = strut.simulate(t.astype(float), x.astype(float), np.zeros(201))
    assert np.array_equal(r["force_n"], expected["force_n"])


def test_non_contiguous_views(strut, reference):
    t, x, v = sine()
    # every other element of arrays twice as long, and a column of a 2-D array
    t2, x2, v2 = sine(n=2 * len(t) - 1, dt=0.5e-3)
    cols = np.stack([x, v], axis=1)
    r = strut.simulate(t2[::2], cols[:, 0], np.full(len(t), 0.6), velocity_m_s=cols[:, 1])
    assert not cols[:, 0].flags["C_CONTIGUOUS"]
    assert np.array_equal(r["force_n"], reference)
    assert np.allclose(t2[::2], t)


def test_wrong_lengths_are_named(strut):
    t, x, v = sine()
    with pytest.raises(hydrostrut.HydrostrutError, match="displacement_m has 500 samples"):
        strut.simulate(t, x[:-1], 0.6)


def test_nan_is_named(strut):
    t, x, v = sine()
    x = x.copy()
    x[7] = np.nan
    with pytest.raises(hydrostrut.HydrostrutError, match=r"displacement_m\[7\]"):
        strut.simulate(t, x, 0.6)


def test_two_dimensional_arrays_are_refused(strut):
    t, x, v = sine()
    with pytest.raises(hydrostrut.HydrostrutError, match="displacement_m"):
        strut.simulate(t, np.stack([x, x]), 0.6)


def test_booleans_are_not_numbers(strut):
    t, x, v = sine()
    with pytest.raises(hydrostrut.HydrostrutError, match="current_1_a"):
        strut.simulate(t, x, True)
    cfg = hydrostrut.default_config()
    cfg["oil"]["volume_m3"] = True
    with pytest.raises(hydrostrut.HydrostrutError, match="oil.volume_m3"):
        hydrostrut.Strut(cfg)


def test_a_length_1_array_is_broadcast_like_a_0_d_one(strut, reference):
    t, x, v = sine()
    for current in (np.array([0.6]), [0.6], (0.6,)):
        r = strut.simulate(t, x, current, velocity_m_s=v)
        assert np.array_equal(r["force_n"], reference), type(current)


def test_complex_and_masked_values_are_refused_without_warnings(strut):
    import warnings

    t, x, v = sine()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # one ComplexWarning per element was the old behaviour
        with pytest.raises(hydrostrut.HydrostrutError, match="displacement_m.*complex"):
            strut.simulate(t, x.astype(complex), 0.6, velocity_m_s=v)
        with pytest.raises(hydrostrut.HydrostrutError, match="current_1_a.*complex"):
            strut.simulate(t, x, 0.6 + 0j, velocity_m_s=v)
    masked = np.ma.masked_array(x, mask=np.arange(len(x)) == 7)
    with pytest.raises(hydrostrut.HydrostrutError, match="displacement_m.*masked"):
        strut.simulate(t, masked, 0.6, velocity_m_s=v)
    # a masked array with nothing masked is its data
    whole = np.ma.masked_array(x, mask=False)
    r = strut.simulate(t, whole, 0.6, velocity_m_s=v)
    assert np.array_equal(r["force_n"], strut.simulate(t, x, 0.6, velocity_m_s=v)["force_n"])


def test_two_d_and_range_errors_name_the_argument_in_one_line(strut):
    t, x, v = sine()
    with pytest.raises(hydrostrut.HydrostrutError) as e:
        strut.simulate(t, np.stack([x, x]), 0.6)
    assert "displacement_m" in str(e.value) and "\n" not in str(e.value), str(e.value)
    assert "(2, 501)" in str(e.value)
    currents = np.full(len(t), 0.6)
    currents[12] = 2.0
    with pytest.raises(hydrostrut.HydrostrutError, match=r"current_1_a\[12\] = 2 A"):
        strut.simulate(t, x, currents, velocity_m_s=v)
