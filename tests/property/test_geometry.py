"""Invariants of cvref.geometry: transforms, warps, resize, flips and quarter turns."""

from __future__ import annotations

import itertools
import tracemalloc

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cvref
from cvref import geometry as g
from cvref.conformance.strategies import images, make_image

ALL = ("uint8", "uint16", "float32", "float64")
INTERP = st.sampled_from(g.INTERPOLATIONS)
BORDER = st.sampled_from([b for b in g.BORDERS if b != "transparent"])
angles = st.floats(-360, 360, allow_nan=False)
shifts = st.floats(-50, 50, allow_nan=False)


def _smooth(h: int, w: int, c: int = 1) -> np.ndarray:
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    planes = [0.5 + 0.25 * np.sin(x / 6 + k) * np.cos(y / 7 - k) for k in range(c)]
    return planes[0] if c == 1 else np.stack(planes, axis=-1)


# --- transforms ----------------------------------------------------------------------


@st.composite
def transforms(draw: st.DrawFn) -> g.Transform:
    kind = draw(st.sampled_from(["translation", "rotation", "scaling", "shear", "projective"]))
    if kind == "translation":
        return g.translation(draw(shifts), draw(shifts))
    if kind == "rotation":
        return g.rotation(draw(angles), (draw(shifts), draw(shifts)))
    if kind == "scaling":
        return g.scaling(draw(st.floats(0.2, 5)), draw(st.floats(0.2, 5)))
    if kind == "shear":
        return g.shear(draw(st.floats(-0.9, 0.9)), draw(st.floats(-0.9, 0.9)))
    noise = draw(st.lists(st.floats(-0.2, 0.2), min_size=9, max_size=9))
    m = np.eye(3) + np.reshape(noise, (3, 3))
    m[2, :2] *= 0.01
    return g.projective(m)


points = st.lists(st.tuples(shifts, shifts), min_size=1, max_size=8).map(np.array)


@given(transforms(), transforms(), points)
def test_composition_is_the_matrix_product_and_applies_in_order(a, b, pts):
    ab = a @ b
    np.testing.assert_array_equal(ab.matrix, a.matrix @ b.matrix)
    np.testing.assert_allclose(ab(pts), a(b(pts)), rtol=1e-9, atol=1e-9)


@given(transforms(), points)
def test_inverse_undoes_the_transform(t, pts):
    np.testing.assert_allclose(t.inverse(t(pts)), pts, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose((t @ t.inverse).matrix, np.eye(3), atol=1e-9)


def test_rotation_is_counter_clockwise_on_screen_and_matches_getrotationmatrix2d():
    # (1, 0) -> (0, -1): the x axis turns up, counter-clockwise as displayed (y down)
    np.testing.assert_array_equal(g.rotation(90)([[1, 0]]), [[0, -1]])
    a, c = 30.0, (12.0, 7.5)
    cos, sin = np.cos(np.radians(a)), np.sin(np.radians(a))
    want = [[cos, sin, (1 - cos) * c[0] - sin * c[1]], [-sin, cos, sin * c[0] + (1 - cos) * c[1]]]
    np.testing.assert_allclose(g.rotation(a, c).matrix[:2], want, rtol=1e-15, atol=1e-13)


def test_transforms_are_immutable():
    t = g.translation(1, 2)
    with pytest.raises(AttributeError):
        t.kind = "rigid"
    with pytest.raises(ValueError, match="read-only"):
        t.matrix[0, 0] = 5


def test_points_at_infinity_are_inf_or_raise_never_zero():
    m = [[1, 0, 0], [0, 1, 0], [1, 0, 0]]  # w = x
    out = g.apply_matrix(m, [[0, 3], [2, 4]])
    assert np.all(np.isinf(out[0]))
    np.testing.assert_array_equal(out[1], [1, 2])
    with pytest.raises(cvref.DegenerateInputError, match=r"points\[0\]"):
        g.apply_matrix(m, [[0, 3]], at_infinity="raise")


def test_validation_names_the_parameter():
    img = np.zeros((4, 4), np.uint8)
    with pytest.raises(cvref.DegenerateInputError, match="matrix"):
        g.warp_affine(img, [[1, 2, 0], [2, 4, 0]])
    with pytest.raises(ValueError, match="matrix must be finite"):
        g.warp_affine(img, [[1, np.nan, 0], [0, 1, 0]])
    with pytest.raises(cvref.ShapeError, match="matrix must be 2x3 or 3x3"):
        g.warp_affine(img, np.eye(2))
    with pytest.raises(ValueError, match="warp_perspective"):
        g.warp_affine(img, [[1, 0, 0], [0, 1, 0], [0.1, 0, 1]])
    with pytest.raises(cvref.ShapeError, match="image"):
        g.warp_affine(np.zeros((0, 4), np.uint8), np.eye(3))
    with pytest.raises(cvref.ShapeError, match="output_shape"):
        g.warp_affine(img, np.eye(3), output_shape=(0, 3))
    with pytest.raises(cvref.ShapeError, match="border_value"):
        g.warp_affine(np.zeros((4, 4, 3)), np.eye(3), border_value=(1, 2))
    with pytest.raises(ValueError, match="border"):
        g.warp_affine(img, np.eye(3), border="mirror")
    with pytest.raises(cvref.ShapeError, match="map_x and map_y"):
        g.remap(img, np.zeros((2, 2)), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="exactly one of output_shape and scale"):
        g.resize(img)


# --- warps ---------------------------------------------------------------------------


@given(images(dtypes=ALL, channels=(1, 2, 3, 4, 5)), INTERP, BORDER)
def test_identity_matrix_returns_the_input(img, interpolation, border):
    for fn in (g.warp_affine, g.warp_perspective):
        out = fn(img, np.eye(3), interpolation=interpolation, border=border)
        assert out.dtype == img.dtype
        np.testing.assert_array_equal(out, img)


@given(
    images(dtypes=ALL, channels=(1, 3)),
    st.integers(-6, 6),
    st.integers(-6, 6),
    INTERP,
    st.floats(0, 1),
)
def test_integer_translation_is_an_array_shift_with_the_border_filled(img, tx, ty, interp, v):
    fill = v if img.dtype.kind == "f" else round(v * np.iinfo(img.dtype).max)
    out = g.translate(img, tx, ty, interpolation=interp, border_value=fill)
    h, w = img.shape[:2]
    want = np.full_like(img, fill)
    ys, xs = np.arange(h) - ty, np.arange(w) - tx  # source row/column of each output
    ok_y, ok_x = (ys >= 0) & (ys < h), (xs >= 0) & (xs < w)
    want[np.ix_(ok_y, ok_x)] = img[np.ix_(ys[ok_y], xs[ok_x])]
    np.testing.assert_array_equal(out, want)


@given(
    st.sampled_from(["bilinear", "bicubic", "lanczos4"]),
    st.floats(-180, 180),
    st.floats(0.8, 1.25),
    st.sampled_from([1, 3]),
)
def test_warp_then_inverse_warp_returns_the_input_away_from_the_borders(interp, angle, k, c):
    img = _smooth(48, 56, c)
    t = g.rotation(angle, (27.5, 23.5)) @ g.scaling(k, center=(27.5, 23.5))
    kw = {"interpolation": interp, "border": "replicate", "cubic_a": -0.5}
    there = g.warp_affine(img, t, **kw)
    back = g.warp_affine(there, t.inverse, **kw)
    # Only pixels whose round trip stays well inside both images.
    y, x = np.mgrid[0:48, 0:56]
    r = np.hypot(x - 27.5, y - 23.5)
    keep = r < 16 * min(k, 1)
    # Bilinear error <= h^2/8 * max|f''| per warp (|f''| <= 0.25 (1/36 + 1/49)); Keys'
    # kernel with a = -0.5 (Catmull-Rom) is third order; Lanczos-4 is close to ideal here.
    tol = {"bilinear": 0.004, "bicubic": 0.0015, "lanczos4": 0.0015}[interp]
    err = np.abs(back - img)[keep]
    assert err.max() <= tol


@given(images(dtypes=ALL, channels=(1, 3)), angles)
def test_warp_perspective_with_an_affine_matrix_equals_warp_affine(img, angle):
    h, w = img.shape[:2]
    t = g.rotation(angle, ((w - 1) / 2, (h - 1) / 2)) @ g.scaling(1.3)
    np.testing.assert_array_equal(g.warp_perspective(img, t), g.warp_affine(img, t))


@given(images(dtypes=ALL, channels=(1, 3)), INTERP, st.floats(-40, 40), st.floats(-40, 40))
def test_remap_with_the_positions_of_a_matrix_equals_the_warp(img, interp, tx, ty):
    h, w = img.shape[:2]
    t = g.rotation(23, (w / 2, h / 2)) @ g.translation(tx / 8, ty / 8)
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    a = t.inverse.matrix
    mx = a[0, 0] * x + (a[0, 1] * y + a[0, 2])
    my = a[1, 0] * x + (a[1, 1] * y + a[1, 2])
    np.testing.assert_array_equal(
        g.remap(img, mx, my, interpolation=interp), g.warp_affine(img, t, interpolation=interp)
    )


@given(images(dtypes=ALL, channels=(1, 3)), INTERP)
def test_transparent_border_keeps_the_destination_where_nothing_lands(img, interp):
    h, w = img.shape[:2]
    dst = make_image((h + 10, w + 10, *img.shape[2:]), img.dtype, "uniform", 3)
    out = g.warp_affine(
        img, g.translation(5, 5), interpolation=interp, border="transparent", out=dst.copy()
    )
    np.testing.assert_array_equal(out[5 : 5 + h, 5 : 5 + w], img)
    frame = np.ones((h + 10, w + 10), bool)
    frame[3 : 7 + h, 3 : 7 + w] = False
    np.testing.assert_array_equal(out[frame], dst[frame])


def test_points_at_infinity_in_a_warp_take_the_border_value():
    img = np.full((8, 8), 100, np.uint8)
    m = np.array([[1.0, 0, 0], [0, 1, 0], [-0.25, 0, 1]])  # source column x = 4 goes to infinity
    out = g.warp_perspective(img, m, inverse=True, border="wrap", border_value=7)
    assert out[0, 4] == 7
    assert out[0, 0] == 100


@given(
    images(dtypes=ALL, channels=(1,)),
    INTERP,
    st.sampled_from(g.BORDERS),
    st.sampled_from(["rotation", "shift", "perspective"]),
)
def test_a_one_channel_axis_warps_like_the_plane(img, interp, border, kind):
    # (H, W, 1) is an image of one channel, not a different layout (nearest used to fail)
    h, w = img.shape
    m = {
        "rotation": g.rotation(23, ((w - 1) / 2, (h - 1) / 2)).matrix,
        "shift": np.array([[1, 0, 0.5], [0, 1, -1.25], [0, 0, 1]]),
        "perspective": np.array([[1, 0.1, 0], [0, 1, 0], [0.01, 0.02, 1]]),
    }[kind]
    warp = g.warp_perspective if kind == "perspective" else g.warp_affine
    kw = dict(interpolation=interp, border=border, border_value=3)
    dst = make_image((h, w), img.dtype.name, "uniform", 2)
    plane = warp(img, m, out=dst.copy(), **kw) if border == "transparent" else warp(img, m, **kw)
    out = warp(
        img[..., None],
        m,
        **kw,
        **({"out": dst[..., None].copy()} if border == "transparent" else {}),
    )
    assert out.shape == (h, w, 1)
    np.testing.assert_array_equal(out[..., 0], plane)
    resized = g.resize(img[..., None], (h + 3, w + 1), interpolation="nearest")
    np.testing.assert_array_equal(
        resized[..., 0], g.resize(img, (h + 3, w + 1), interpolation="nearest")
    )


def test_memory_of_a_4k_rgb_warp_is_input_output_and_a_bounded_band():
    img = make_image((2160, 3840, 3), "uint8", "uniform", 1)
    t = g.rotation(17, (1919.5, 1079.5)) @ g.scaling(1.1, center=(1919.5, 1079.5))
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        out = g.warp_affine(img, t)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    extra = peak - out.nbytes
    assert extra < 64 * 2**20, f"{extra / 2**20:.1f} MiB beyond the output"


# --- resize --------------------------------------------------------------------------


@given(st.integers(1, 12), st.integers(1, 12), st.data())
def test_area_resize_spreads_an_infinite_pixel_over_its_area_only(h, w, data):
    # zero-overlap taps multiplied inf by 0 and put NaN in pixels that do not cover it
    rows, cols = data.draw(st.integers(1, 2 * h)), data.draw(st.integers(1, 2 * w))
    i, j = data.draw(st.integers(0, h - 1)), data.draw(st.integers(0, w - 1))
    img = np.ones((h, w))
    img[i, j] = np.inf
    out = g.resize(img, (rows, cols), interpolation="area")
    assert not np.isnan(out).any() or rows > h or cols > w  # enlarging interpolates
    if rows <= h and cols <= w:
        sy, sx = h / rows, w / cols
        cover_r = [(r * sy < i + 1) and ((r + 1) * sy > i) for r in range(rows)]
        cover_c = [(c * sx < j + 1) and ((c + 1) * sx > j) for c in range(cols)]
        np.testing.assert_array_equal(np.isinf(out), np.outer(cover_r, cover_c))


@given(images(dtypes=ALL, channels=(1, 2, 3, 4)), st.sampled_from(g.RESIZE_METHODS))
def test_resize_by_one_is_the_identity(img, method):
    np.testing.assert_array_equal(g.resize(img, img.shape[:2], interpolation=method), img)
    np.testing.assert_array_equal(g.resize(img, scale=1.0, interpolation=method), img)


@given(images(dtypes=("float64",), channels=(1, 3)), st.integers(1, 4), st.integers(1, 4))
def test_area_resize_by_integer_factors_is_the_block_mean(img, fy, fx):
    h, w = (img.shape[0] // fy) * fy, (img.shape[1] // fx) * fx
    if h == 0 or w == 0:
        return
    crop = img[:h, :w]
    out = g.resize(crop, (h // fy, w // fx), interpolation="area")
    blocks = crop.reshape(h // fy, fy, w // fx, fx, *img.shape[2:]).mean(axis=(1, 3))
    np.testing.assert_allclose(out, blocks, rtol=1e-12, atol=1e-15)


def test_resize_scale_versus_output_shape():
    img = np.arange(10, dtype=np.float64).reshape(1, 10)
    # scale=0.25: 2 pixels, 4 source pixels each (centres 1.5, 5.5); size 2: 5 each (2, 7)
    np.testing.assert_array_equal(g.resize(img, scale=(1, 0.25)), [[1.5, 5.5]])
    np.testing.assert_array_equal(g.resize(img, (1, 2)), [[2.0, 7.0]])


# --- flips and quarter turns ----------------------------------------------------------


def test_flip_and_rotate90_generate_the_dihedral_group():
    img = np.arange(20, dtype=np.uint8).reshape(4, 5)
    square = np.arange(25, dtype=np.uint8).reshape(5, 5)
    r, f = g.rotate90, lambda a: g.flip(a, "horizontal")
    for a in (img, square):
        np.testing.assert_array_equal(r(r(r(r(a)))), a)
        np.testing.assert_array_equal(f(f(a)), a)
        np.testing.assert_array_equal(f(r(f(a))), r(a, -1))  # f r f = r^-1
        np.testing.assert_array_equal(g.flip(a, "vertical"), r(f(r(a)), -1))
        np.testing.assert_array_equal(g.flip(a, "both"), r(a, 2))
    words = {
        tuple(r(f(square) if m else square, k).ravel())
        for k, m in itertools.product(range(4), (0, 1))
    }
    assert len(words) == 8
    closed = {tuple(r(np.array(w, np.uint8).reshape(5, 5)).ravel()) for w in words}
    closed |= {tuple(f(np.array(w, np.uint8).reshape(5, 5)).ravel()) for w in words}
    assert closed == words


@given(images(dtypes=ALL, channels=(1, 3)), st.integers(-3, 3))
def test_rotate_by_quarter_turns_loose_equals_rotate90(img, k):
    out = g.rotate(img, 90 * k, output="loose", interpolation="nearest")
    np.testing.assert_array_equal(out, g.rotate90(img, k))


def test_rotate_loose_holds_the_whole_image():
    img = np.ones((30, 50), np.float64)
    out = g.rotate(img, 30, output="loose", interpolation="nearest")
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    assert out.shape == (int(np.ceil(s * 49 + c * 29)) + 1, int(np.ceil(c * 49 + s * 29)) + 1)
    assert out.sum() == pytest.approx(img.sum(), rel=0.02)


def test_course_worked_example_rotate_a_licence_plate_then_shear():
    # A synthetic plate: white board, black frame, dark "characters".
    plate = np.full((60, 200, 3), 235, np.uint8)
    plate[:3], plate[-3:], plate[:, :3], plate[:, -3:] = 0, 0, 0, 0
    for i in range(7):
        plate[15:45, 15 + 25 * i : 30 + 25 * i] = (20, 20, 90)
    h, w = plate.shape[:2]
    centre = ((w - 1) / 2, (h - 1) / 2)
    rotated = g.rotate(plate, -15, output="loose")
    sheared = g.warp_affine(
        rotated,
        g.shear(0.3, center=((rotated.shape[1] - 1) / 2, (rotated.shape[0] - 1) / 2)),
        output_shape=(rotated.shape[0], rotated.shape[1] + 30),
    )
    assert rotated.dtype == sheared.dtype == np.uint8
    assert rotated.shape[0] > h
    assert rotated.shape[1] > w
    # The plate's centre pixel stays at the centre of each result.
    assert tuple(rotated[rotated.shape[0] // 2, rotated.shape[1] // 2]) == tuple(plate[30, 100])
    # The same composite as one warp: shear after rotation (matrix product order).
    t = g.shear(0.3, center=centre) @ g.rotation(-15, centre)
    once = g.warp_affine(plate, t, interpolation="nearest")
    assert np.count_nonzero(once) > 0.7 * once.size / 3
