"""What the registry cannot express for `cvref.compat.colour`: errors, output dtypes,
scalars and single pixels, NaN handling and the keyword arguments, each checked
against colour-science itself where it gives an answer."""

from __future__ import annotations

import warnings

import colour
import numpy as np
import pytest

from cvref import ShapeError
from cvref.compat import colour as cc

TRIPLE_FUNCTIONS = [
    "sRGB_to_XYZ",
    "XYZ_to_sRGB",
    "XYZ_to_Lab",
    "Lab_to_XYZ",
    "XYZ_to_Luv",
    "Luv_to_XYZ",
    "RGB_to_HSV",
    "HSV_to_RGB",
    "RGB_to_HSL",
    "HSL_to_RGB",
    "RGB_to_YCbCr",
    "YCbCr_to_RGB",
    "RGB_to_CMY",
    "CMY_to_RGB",
    "CMY_to_CMYK",
]


def oracle(name, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return getattr(colour, name)(*args, **kwargs)


def assert_same(got, want):
    got, want = np.asarray(got), np.asarray(want)
    assert got.shape == want.shape
    assert got.dtype == want.dtype
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("name", TRIPLE_FUNCTIONS)
@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.float32, np.float64, np.int64, bool])
def test_any_real_dtype_gives_float64_like_colour(name, dtype):
    x = (np.arange(24).reshape(2, 4, 3) % 3).astype(dtype)
    got = getattr(cc, name)(x)
    assert got.dtype == np.float64
    assert_same(got, oracle(name, x))


@pytest.mark.parametrize("name", TRIPLE_FUNCTIONS)
def test_single_pixel_and_list_input(name):
    rng = np.random.default_rng(7)
    for _ in range(50):
        x = rng.uniform(-0.5, 1.5, 3)
        assert_same(getattr(cc, name)(x), oracle(name, x))
        assert_same(getattr(cc, name)(x.tolist()), oracle(name, x.tolist()))
        assert_same(getattr(cc, name)(x[None, None]), oracle(name, x[None, None]))


def test_single_pixel_hsl_differs_from_a_row_of_one_as_in_colour():
    x = np.array([1.2, 0.5, 0.4])  # H > 1: blue's hue is formed differently for a (3,) pixel
    assert_same(cc.HSL_to_RGB(x), oracle("HSL_to_RGB", x))
    assert_same(cc.HSL_to_RGB(x[None]), oracle("HSL_to_RGB", x[None]))


@pytest.mark.parametrize("name", ["cctf_encoding", "cctf_decoding"])
def test_cctf_scalars_dtypes_and_shapes(name):
    for value in (0.5, np.float32(0.25), 128, np.uint8(3), [0.1, 0.2], np.zeros((2, 3, 4))):
        got, want = getattr(cc, name)(value), oracle(name, value)
        assert type(got) is type(want)
        assert_same(got, want)
    assert type(getattr(cc, name)(0.5)) is np.float64


def test_cctf_thresholds_are_colours():
    x = np.array([0.0031308, 0.040449936, 0.04045, -0.1, 1.5])
    assert_same(cc.cctf_encoding(x), oracle("cctf_encoding", x))
    assert_same(cc.cctf_decoding(x), oracle("cctf_decoding", x))
    assert cc.cctf_decoding(0.040449936) == 0.040449936 / 12.92  # linear segment


def test_cctf_names():
    assert cc.cctf_encoding(0.5, function="srgb") == cc.cctf_encoding(0.5)
    with pytest.raises(NotImplementedError, match=r"function='Gamma 2\.2'"):
        cc.cctf_encoding(0.5, function="Gamma 2.2")
    with pytest.raises(NotImplementedError, match="function='ST 2084'"):
        cc.cctf_decoding(0.5, function="ST 2084")
    with pytest.raises(TypeError, match="function"):
        cc.cctf_decoding(0.5, function=None)


SPECIAL = np.array([0.0, 1.0, -1.0, 0.5, np.nan, np.inf, -np.inf, 1e-300, -0.0, 2.0, 1 / 3])
GRID = np.array(np.meshgrid(SPECIAL, SPECIAL, SPECIAL)).reshape(3, -1).T


@pytest.mark.parametrize("name", [n for n in TRIPLE_FUNCTIONS if n != "HSL_to_RGB"])
@pytest.mark.parametrize("scale", [1.0, 100.0])
def test_nan_inf_and_signed_zeros_like_colour(name, scale):
    x = GRID * scale
    got, want = getattr(cc, name)(x), oracle(name, x)
    assert_same(got, want)
    finite = np.isfinite(want)
    assert np.array_equal(np.signbit(got[finite]), np.signbit(want[finite]))


def test_hsl_to_rgb_nan_like_colour():
    x = GRID[~np.isinf(GRID).any(axis=1)]
    assert_same(cc.HSL_to_RGB(x), oracle("HSL_to_RGB", x))


def test_safe_division_zeroes_nan_quotients():
    # black has no chromaticity: colour gives (0, -0, -0), not NaN
    assert cc.XYZ_to_Luv([0.0, 0.0, 0.0]).tolist() == [0.0, 0.0, 0.0]
    out = cc.XYZ_to_Luv([np.nan, 0.5, 0.5])
    assert np.isfinite(out).all()
    assert_same(out, oracle("XYZ_to_Luv", np.array([np.nan, 0.5, 0.5])))
    assert_same(cc.Luv_to_XYZ([0.0, 5.0, 0.0]), oracle("Luv_to_XYZ", np.array([0.0, 5.0, 0.0])))


def test_xyz_to_lab_nan_stays_in_its_channels():
    out = cc.XYZ_to_Lab([np.nan, 0.5, 0.5])
    assert np.isnan(out[1])
    assert np.isfinite(out[[0, 2]]).all()


def test_shape_errors_name_the_parameter():
    with pytest.raises(ShapeError, match="XYZ must have 3 values"):
        cc.XYZ_to_Lab(np.zeros(4))
    with pytest.raises(ShapeError, match="RGB must have 3 values"):
        cc.RGB_to_HSV(np.zeros((5, 4)))
    with pytest.raises(ShapeError, match="CMYK must have 4 values"):
        cc.CMYK_to_CMY(np.zeros(3))
    with pytest.raises(ShapeError, match="illuminant must be CIE xy"):
        cc.XYZ_to_Lab([0.5, 0.5, 0.5], illuminant=[0.3127, 0.329, 1.0])
    with pytest.raises(ShapeError, match="K must be"):
        cc.RGB_to_YCbCr([0.5, 0.5, 0.5], K=[0.2126, 0.0722, 0.1])
    with pytest.raises(TypeError, match="RGB must be a real numeric array"):
        cc.RGB_to_HSV(np.array([1 + 1j, 0, 0]))
    with pytest.raises(ValueError, match="illuminant must be finite"):
        cc.XYZ_to_Luv([0.5, 0.5, 0.5], illuminant=[0.3, 0.0])


def test_chromatic_adaptation_arguments():
    x = np.array([0.5, 0.2, 0.1])
    d50 = np.array([0.3457, 0.3585])
    for transform in ("CAT02", "bradford", "Von Kries", "XYZ Scaling", None):
        for name in ("sRGB_to_XYZ", "XYZ_to_sRGB"):
            assert_same(
                getattr(cc, name)(x, d50, transform),
                oracle(name, x, d50, chromatic_adaptation_transform=transform),
            )
    # the default path applies the (near-identity) CAT02 matrix, as colour does
    many = np.random.default_rng(1).uniform(0, 1, (1000, 3))
    bare = cc.sRGB_to_XYZ(many, chromatic_adaptation_transform=None)
    assert not np.array_equal(cc.sRGB_to_XYZ(many), bare)
    assert_same(cc.sRGB_to_XYZ(many), oracle("sRGB_to_XYZ", many))
    assert_same(
        cc.sRGB_to_XYZ(x, apply_cctf_decoding=False),
        oracle("sRGB_to_XYZ", x, apply_cctf_decoding=False),
    )
    assert_same(
        cc.XYZ_to_sRGB(x, apply_cctf_encoding=False),
        oracle("XYZ_to_sRGB", x, apply_cctf_encoding=False),
    )
    with pytest.raises(NotImplementedError, match="chromatic_adaptation_transform='CAT16'"):
        cc.sRGB_to_XYZ(x, d50, "CAT16")
    with pytest.raises(ValueError, match="chromatic_adaptation_transform must be one of"):
        cc.XYZ_to_sRGB(x, d50, "bogus")


def test_ycbcr_outputs_and_table():
    assert set(cc.WEIGHTS_YCBCR) == set(colour.WEIGHTS_YCBCR)
    for key, k in cc.WEIGHTS_YCBCR.items():
        np.testing.assert_array_equal(k, colour.WEIGHTS_YCBCR[key])
    x = np.array([[1.0, 0.0, 0.0], [0.2, 0.9, -0.3], [np.nan, 0.5, 0.5]])
    for kwargs in ({}, {"out_int": True}, {"out_int": True, "clamp_int": False, "out_bits": 10}):
        got = cc.RGB_to_YCbCr(x, **kwargs)
        with np.errstate(invalid="ignore"):
            want = oracle("RGB_to_YCbCr", x, **kwargs)
        assert_same(got, want)
    assert cc.RGB_to_YCbCr(x, out_int=True).dtype == np.int64
    assert_same(cc.RGB_to_YCbCr(x[0], foo=1), oracle("RGB_to_YCbCr", x[0], foo=1))
    with pytest.raises(TypeError, match="out_bits must be an int"):
        cc.RGB_to_YCbCr(x, out_bits=8.0)


def test_ycbcr_rounds_half_away_from_zero():
    k = np.arange(0, 20) + 0.5
    x = np.stack([k, np.full_like(k, 128), np.full_like(k, 128)], axis=-1)
    kw = dict(in_bits=8, in_legal=False, in_int=True, out_bits=8, out_legal=False, out_int=True)
    assert_same(cc.YCbCr_to_RGB(x, **kw), oracle("YCbCr_to_RGB", x, **kw))
    assert_same(
        cc.YCbCr_to_RGB(-x, clamp_int=False, **kw),
        oracle("YCbCr_to_RGB", -x, clamp_int=False, **kw),
    )


def test_delta_e_methods_scalars_and_broadcasting():
    a = np.array([50.0, 2.6772, -79.7751])
    b = np.array([50.0, 0.0, -82.7485])
    for method in ("CIE 2000", "cie2000", "CIE2000", "cie 2000", "CIE 1976", "cie1976"):
        got, want = cc.delta_E(a, b, method), oracle("delta_E", a, b, method=method)
        assert type(got) is type(want) is np.float64
        assert got == want
    lab = np.random.default_rng(3).uniform((0, -100, -100), (100, 100, 100), (4, 5, 3))
    assert_same(cc.delta_E(lab, b), oracle("delta_E", lab, b))
    assert_same(cc.delta_E(lab.astype(np.float32), b), oracle("delta_E", lab.astype(np.float32), b))
    assert cc.delta_E(a, b, textiles=False) == cc.delta_E(a, b)
    assert cc.delta_E(a, b, kL=2) == oracle("delta_E", a, b, kL=2)  # ignored by both
    with pytest.raises(NotImplementedError, match="textiles"):
        cc.delta_E(a, b, textiles=True)
    with pytest.raises(NotImplementedError, match="method='CMC'"):
        cc.delta_E(a, b, "CMC")
    with pytest.raises(ValueError, match="method must be one of"):
        cc.delta_E(a, b, "cie-2000")


def test_inputs_are_not_modified():
    x = np.array([[0.2, np.nan, 1.5], [0.0, 0.0, 0.0]])
    before = x.copy()
    for name in TRIPLE_FUNCTIONS:
        getattr(cc, name)(x)
    cc.delta_E(x, x[::-1])
    np.testing.assert_array_equal(x, before)


def test_defaults_match_colours_signatures():
    import inspect

    for name in [*TRIPLE_FUNCTIONS, "CMYK_to_CMY", "cctf_encoding", "cctf_decoding", "delta_E"]:
        ours = inspect.signature(getattr(cc, name)).parameters
        theirs = inspect.signature(getattr(colour, name)).parameters
        assert list(ours) == list(theirs), name
        for p, q in zip(ours.values(), theirs.values(), strict=True):
            if isinstance(q.default, np.ndarray):
                np.testing.assert_array_equal(p.default, q.default)
            else:
                assert p.default == q.default, (name, p.name)
