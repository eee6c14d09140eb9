"""What the registry cannot express about `cvref.compat.skimage`'s colour functions:
errors, warnings, output dtypes and NaN handling, each compared with scikit-image."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from skimage import color

from cvref.compat import skimage as ours

CONVERSIONS = [
    "rgb2gray",
    "rgb2hsv",
    "hsv2rgb",
    "rgb2xyz",
    "xyz2rgb",
    "xyz2lab",
    "lab2xyz",
    "rgb2lab",
    "lab2rgb",
    "xyz2luv",
    "luv2xyz",
    "rgb2luv",
    "luv2rgb",
    "rgb2ycbcr",
    "ycbcr2rgb",
    "rgb2yuv",
    "yuv2rgb",
]
LIST_FAILURES = ("rgb2hsv", "xyz2luv", "ycbcr2rgb")
WITH_WHITE = ["xyz2lab", "lab2xyz", "rgb2lab", "lab2rgb", "xyz2luv", "luv2xyz"]
DTYPES = [
    np.uint8,
    np.uint16,
    np.uint32,
    np.int8,
    np.int16,
    np.int32,
    np.int64,
    np.float16,
    np.float32,
    np.float64,
    bool,
]


def _both(name, *args, **kwargs):
    """(ours, theirs), each a value or the exception raised, theirs' warnings silenced."""
    results = []
    for fn in (getattr(ours, name), getattr(color, name)):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                results.append(fn(*args, **kwargs))
        except Exception as exc:
            results.append(exc)
    return results


def _public_type(exc):
    """The exception's class, or its first builtin base for numpy's private ones
    (UFuncTypeError -> TypeError)."""
    for cls in type(exc).__mro__:
        if cls.__module__ in ("builtins", "numpy.exceptions"):
            return cls
    return type(exc)


def _assert_same_outcome(name, *args, **kwargs):
    got, want = _both(name, *args, **kwargs)
    if isinstance(want, Exception):
        assert isinstance(got, _public_type(want)), f"{name}: raised {got!r}, not {want!r}"
        return
    assert not isinstance(got, Exception), f"{name}: raised {got!r}"
    assert type(got) is type(want)
    assert got.dtype == want.dtype
    assert got.shape == want.shape
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("name", CONVERSIONS)
@pytest.mark.parametrize("dtype", DTYPES, ids=lambda d: np.dtype(d).name)
def test_output_dtype_and_values_for_every_input_dtype(name, dtype):
    rng = np.random.default_rng(0)
    if np.dtype(dtype) == bool:
        x = rng.random((4, 3)) < 0.5
    elif np.dtype(dtype).kind in "ui":
        info = np.iinfo(dtype)
        x = rng.integers(info.min, info.max, (4, 3), endpoint=True, dtype=dtype)
    else:
        x = (rng.random((4, 3)) * 2 - 0.5).astype(dtype)
    _assert_same_outcome(name, x)


@pytest.mark.parametrize("name", CONVERSIONS)
@pytest.mark.parametrize(
    ("shape", "axis"),
    [((4, 5), -1), ((4, 5, 4), -1), ((3, 4, 5), 3), ((3, 4, 5), -4), ((3, 4, 5), 1.0)],
)
def test_bad_channels_and_axes_raise_like_skimage(name, shape, axis):
    got, want = _both(name, np.ones(shape) * 0.5, channel_axis=axis)
    assert isinstance(want, Exception)
    assert isinstance(got, type(want))
    if isinstance(want, np.exceptions.AxisError) or "size 3" in str(want):
        assert "channel_axis" in str(got)


@pytest.mark.parametrize("name", [*CONVERSIONS, "deltaE_cie76"])
def test_complex_input_is_a_value_error(name):
    x = np.ones((2, 3), complex)
    args = (x, x) if name.startswith("deltaE") else (x,)
    got, want = _both(name, *args)
    assert isinstance(want, ValueError)
    assert isinstance(got, ValueError)
    assert "complex" in str(got)


@pytest.mark.parametrize("name", CONVERSIONS)
def test_channel_axis_none_means_last(name):
    x = np.random.default_rng(1).random((2, 4, 3))
    _assert_same_outcome(name, x, channel_axis=None)


@pytest.mark.parametrize("name", WITH_WHITE)
@pytest.mark.parametrize(
    ("illuminant", "observer"), [("F2", "2"), ("D65", "3"), ("A", 2), (65, "2"), ("d65", "r")]
)
def test_illuminant_and_observer_checks(name, illuminant, observer):
    x = np.full((2, 3), 0.4)
    got, want = _both(name, x, illuminant, observer)
    if isinstance(want, Exception):
        assert isinstance(got, type(want))
        assert "illuminant" in str(got) or "observer" in str(got)
        if isinstance(want, AttributeError):
            assert isinstance(got, TypeError)  # and an AttributeError, as scikit-image's
    else:
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize(("name", "to"), [("lab2xyz", "XYZ"), ("lab2rgb", "sRGB")])
def test_negative_z_is_clipped_with_skimage_warning(name, to):
    lab = np.array([[50.0, 0.0, 150.0], [10.0, 0.0, 100.0], [50.0, 0.0, 0.0]])
    with pytest.warns(UserWarning, match="2 negative Z values") as ours_record:
        got = getattr(ours, name)(lab)
    with pytest.warns(UserWarning, match="2 negative Z values") as theirs_record:
        want = getattr(color, name)(lab)
    assert str(ours_record[0].message) == str(theirs_record[0].message)
    assert f"to {to} color space" in str(ours_record[0].message)
    assert ours_record[0].filename == __file__  # the warning points at the caller
    np.testing.assert_array_equal(got, want)


def test_no_warning_without_negative_z():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ours.lab2xyz(np.array([[50.0, 10.0, -20.0]]))


def test_single_float32_pixel_with_clipped_z_comes_back_float64():
    lab = np.array([50.0, 0.0, 150.0], np.float32)
    got, want = _both("lab2xyz", lab)
    assert got.dtype == want.dtype == np.float64
    np.testing.assert_array_equal(got, want)


def test_xyz2rgb_clips_to_unit_range_without_warning_and_keeps_nan():
    xyz = np.array([[2.0, 2.0, 2.0], [-1.0, 0.2, 0.3], [np.nan, 0.5, 0.5], [np.inf, 0, 0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = ours.xyz2rgb(xyz)
    want = color.xyz2rgb(xyz)
    np.testing.assert_array_equal(got, want)
    assert np.nanmin(got) >= 0
    assert np.nanmax(got) <= 1
    assert np.isnan(got[2]).all()


@pytest.mark.parametrize("name", [n for n in CONVERSIONS if n != "rgb2hsv"])
def test_nan_and_inf_propagate_like_skimage(name):
    x = np.random.default_rng(2).random((6, 3))
    x[0, 0], x[1, 1], x[2, 2], x[3] = np.nan, np.inf, -np.inf, np.nan
    _assert_same_outcome(name, x)


def test_rgb2hsv_nan_pixel_is_zero_where_skimage_is_undefined():
    rgb = np.array([[np.nan, 0.5, 0.2], [np.inf, 0.5, 0.2], [0.2, 0.4, 0.6]])
    got = ours.rgb2hsv(rgb)
    want = color.rgb2hsv(rgb)
    assert got[0].tolist() == [0.0, 0.0, 0.0]
    np.testing.assert_array_equal(got[0, 1:], want[0, 1:])  # S and V agree; H is garbage there
    np.testing.assert_array_equal(got[1:], want[1:])


def test_hsv2rgb_negative_and_nan_hue_follow_the_uint8_cast():
    hsv = np.array([[-0.5, 1.0, 1.0], [100.3, 0.5, 0.8], [np.nan, 0.5, 0.5], [1e12, 1, 1]])
    got, want = _both("hsv2rgb", hsv)
    np.testing.assert_array_equal(got, want)


def test_ycbcr2rgb_integer_offsets_wrap_around_and_bool_int8_raise():
    y = np.array([[0, 0, 0], [16, 128, 128], [235, 240, 16]], np.uint8)
    _assert_same_outcome("ycbcr2rgb", y)
    _assert_same_outcome("ycbcr2rgb", y.astype(np.uint16))
    _assert_same_outcome("ycbcr2rgb", y.astype(np.float16))
    with pytest.raises(TypeError, match="bool"):
        ours.ycbcr2rgb(y > 0)
    with pytest.raises(OverflowError, match="int8"):
        ours.ycbcr2rgb(y.view(np.int8))
    with pytest.raises(TypeError):
        color.ycbcr2rgb(y > 0)
    with pytest.raises(OverflowError):
        color.ycbcr2rgb(y.view(np.int8))


def test_longdouble_is_refused_like_skimage():
    got, want = _both("rgb2lab", np.ones((2, 3), np.longdouble))
    assert isinstance(want, ValueError)
    assert isinstance(got, ValueError)


def test_empty_and_single_pixel_shapes():
    for name in CONVERSIONS:
        _assert_same_outcome(name, np.zeros((0, 3)))
        _assert_same_outcome(name, np.array([0.2, 0.5, 0.7]))
        if name not in LIST_FAILURES:
            _assert_same_outcome(name, [0.2, 0.5, 0.7])
    # scikit-image fails on lists there (AttributeError, TypeError); this profile takes them
    for name in LIST_FAILURES:
        got = getattr(ours, name)([0.2, 0.5, 0.7])
        np.testing.assert_array_equal(got, getattr(color, name)(np.array([0.2, 0.5, 0.7])))


def test_gray2rgb_keeps_dtype_and_checks_the_axis():
    img = np.arange(6, dtype=np.uint8).reshape(2, 3)
    for axis in (-3, -2, -1, 0, 1, 2):
        _assert_same_outcome("gray2rgb", img, channel_axis=axis)
    for axis in (3, -4, None):
        got, want = _both("gray2rgb", img, channel_axis=axis)
        assert isinstance(want, Exception)
        assert isinstance(got, type(want))
        assert "channel_axis" in str(got)
    assert ours.gray2rgb(img).dtype == np.uint8


def test_inputs_are_not_modified():
    rng = np.random.default_rng(3)
    for name in CONVERSIONS:
        for dtype in (np.float32, np.float64, np.uint8):
            x = (rng.random((5, 3)) * 200).astype(dtype)
            before = x.copy()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                getattr(ours, name)(x)
            np.testing.assert_array_equal(x, before)


@pytest.mark.parametrize("name", ["deltaE_cie76", "deltaE_ciede2000"])
def test_delta_e_dtypes_shapes_and_errors(name):
    rng = np.random.default_rng(4)
    lab1 = rng.uniform([0, -100, -100], [100, 100, 100], (5, 3))
    lab2 = rng.uniform([0, -100, -100], [100, 100, 100], (5, 3))
    for d1, d2 in [
        (np.float32, np.float32),
        (np.float16, np.float32),
        (np.float32, np.float64),
        (np.uint8, np.float32),
        (np.int16, np.int16),
    ]:
        _assert_same_outcome(name, lab1.astype(d1), lab2.astype(d2))
    _assert_same_outcome(name, lab1[0], lab2[0])  # a 0-d result
    _assert_same_outcome(name, lab1[:, :2], lab2[:, :2])  # 2 channels: ValueError
    _assert_same_outcome(name, np.c_[lab1, lab1[:, :1]], np.c_[lab2, lab2[:, :1]])  # 4th ignored
    _assert_same_outcome(name, lab1[:, None], lab2[None])  # broadcast
    _assert_same_outcome(name, lab1.astype(complex), lab2)
    _assert_same_outcome(name, lab1.T, lab2.T, channel_axis=0)


def test_ciede2000_weights_channel_axis_and_ndim():
    rng = np.random.default_rng(5)
    lab1 = rng.uniform([0, -100, -100], [100, 100, 100], (4, 2, 3)).astype(np.float32)
    lab2 = rng.uniform([0, -100, -100], [100, 100, 100], (4, 2, 3)).astype(np.float32)
    _assert_same_outcome("deltaE_ciede2000", lab1, lab2, kL=np.float64(2))  # float64 result
    _assert_same_outcome("deltaE_ciede2000", lab1, lab2, kL=2, kC=0.5, kH=3)
    for axis in (-1, 2, 5, -4):  # taken modulo ndim
        _assert_same_outcome("deltaE_ciede2000", lab1, lab2, channel_axis=axis)
    for axis in (0, 7, -3):  # ignored for a single pair
        _assert_same_outcome("deltaE_ciede2000", lab1[0, 0], lab2[0, 0], channel_axis=axis)
    with pytest.raises(ValueError, match="same number of dimensions"):
        ours.deltaE_ciede2000(lab1, lab2[0])
    with pytest.raises(ValueError):
        color.deltaE_ciede2000(lab1, lab2[0])


def test_ciede2000_zero_weight_gives_inf_without_a_warning():
    lab1, lab2 = np.array([[50.0, 10, 10]]), np.array([[60.0, 10, 10]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = ours.deltaE_ciede2000(lab1, lab2, kL=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        want = color.deltaE_ciede2000(lab1, lab2, kL=0)
    np.testing.assert_array_equal(got, want)


def test_delta_e_special_values_match():
    values = np.array([0.0, 1.0, -1.0, np.nan, np.inf, -np.inf, 1e-300, 1e300])
    grid = np.array(np.meshgrid(values, values, values, indexing="ij")).reshape(3, -1).T
    lab1 = np.repeat(grid, len(grid), axis=0)
    lab2 = np.tile(grid, (len(grid), 1))
    for name in ("deltaE_cie76", "deltaE_ciede2000"):
        _assert_same_outcome(name, lab1, lab2)
