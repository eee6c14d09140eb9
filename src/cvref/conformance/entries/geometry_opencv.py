"""OpenCV's warps and their helpers against cv2: warpAffine, warpPerspective, remap, maps.

Exact entries run cv2 with IPP off (``ipp=False`` on both sides); the default-IPP
entries cover only the cases OpenCV 5.1 hands to IPP (warpAffine NEAREST/LINEAR and
warpPerspective LINEAR, 32F C1 NEAREST, on 1, 3 or 4 channels of uint8/uint16/float32
with BORDER_CONSTANT or BORDER_REPLICATE), whose arithmetic is not public: there cvref
follows a measured model and the tiers are what was measured.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref.compat import _opencv_geometry as cvg
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close, Lsb
from cvref.conformance.entries._common import opencv_entry
from cvref.conformance.strategies import images, make_image

KINDS = ("random", "rotation", "translation", "scale")
_ALL_DEPTHS = ("uint8", "uint16", "float32", "float64")
#: Destination widths: every width 1..40 (the scalar tail is W % 16) and a few wider.
WIDTHS = st.one_of(st.integers(1, 40), st.sampled_from([47, 48, 63, 64, 65, 100, 129]))


def _matrix(rng: np.random.Generator, kind: str, w: int, h: int) -> np.ndarray:
    """A 2x3 source -> destination matrix of one family, about the image centre."""
    cx, cy = (w - 1) / 2, (h - 1) / 2
    if kind == "translation":
        return np.array([[1.0, 0, rng.integers(-8, 9)], [0, 1, rng.integers(-8, 9)]])
    if kind == "scale":
        s = float(rng.choice([0.5, 2.0]))
        return cvg.getRotationMatrix2D((cx, cy), 0.0, s)
    if kind == "rotation":
        angle = float(rng.choice([90, 180, -90, 270, 45, 30, rng.uniform(-180, 180)]))
        return cvg.getRotationMatrix2D((cx, cy), angle, 1.0)
    m = cvg.getRotationMatrix2D((cx, cy), rng.uniform(-180, 180), rng.uniform(0.6, 1.7))
    m[:, :2] = m[:, :2] @ np.array([[1.0, rng.uniform(-0.25, 0.25)], [0.0, 1.0]])
    m[:, 2] += rng.uniform(-5, 5, 2)
    return m


def _perspective(rng: np.random.Generator, kind: str, w: int, h: int) -> np.ndarray:
    m = np.vstack([_matrix(rng, kind, w, h), [0.0, 0.0, 1.0]])
    if kind == "random":
        m[2, :2] = rng.uniform(-2e-3, 2e-3, 2)
    return m


def _border_value(rng: np.random.Generator, img: np.ndarray) -> Any:
    top = 1.0 if img.dtype.kind == "f" else float(np.iinfo(img.dtype).max)
    if rng.random() < 0.3:
        return float(rng.uniform(0, top))
    return tuple(float(v) for v in rng.uniform(0, top, 4))


@st.composite
def warp_cases(
    draw: st.DrawFn,
    kind: str = "affine",
    dtypes: tuple[str, ...] = ("uint8", "uint16", "float32"),
    channels: tuple[int, ...] = (1, 3, 4),
    inters: tuple[int, ...] = (0, 1, 2),
    borders: tuple[int, ...] = (0, 1, 2, 3, 4, 5),
) -> Case:
    """A warpAffine / warpPerspective call: image, matrix family, dsize, flags, border."""
    img = draw(images(dtypes=dtypes, channels=channels))
    inter = draw(st.sampled_from(inters))
    border = draw(st.sampled_from(borders))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    family = draw(st.sampled_from(KINDS))
    h, w = img.shape[:2]
    m = (_matrix if kind == "affine" else _perspective)(rng, family, w, h)
    flags = inter
    if draw(st.booleans()):  # pass the destination -> source map instead
        m = cvg._invert_affine(m) if kind == "affine" else np.linalg.inv(m)
        flags |= cvg.WARP_INVERSE_MAP
    same = draw(st.integers(0, 4)) == 0
    dsize = (w, h) if same else (draw(WIDTHS), draw(st.integers(1, 40)))
    kwargs: dict[str, Any] = {"flags": flags, "borderMode": border}
    if border == cvg.BORDER_CONSTANT:
        kwargs["borderValue"] = _border_value(rng, img)
    if border == cvg.BORDER_TRANSPARENT:
        shape = (dsize[1], dsize[0], *img.shape[2:])
        kwargs["dst"] = make_image(shape, img.dtype, "uniform", int(rng.integers(2**31)))
    return Case((img, m, dsize), kwargs, label=family)


@st.composite
def remap_cases(
    draw: st.DrawFn,
    dtypes: tuple[str, ...] = ("uint8", "uint16", "float32"),
    channels: tuple[int, ...] = (1, 3, 4),
    inters: tuple[int, ...] = (0, 1, 2),
    maps: tuple[str, ...] = ("xy", "x and y", "relative", "fixed", "fixed nearest"),
) -> Case:
    """A remap call: float maps (one (H, W, 2) or two planes, absolute or relative) or
    fixed-point maps from convertMaps."""
    img = draw(images(dtypes=dtypes, channels=channels))
    inter = draw(st.sampled_from(inters))
    kind = draw(st.sampled_from(maps))
    if kind == "fixed nearest":
        inter = cvg.INTER_NEAREST
    border = draw(st.sampled_from([0, 1, 2, 3, 4, 5]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    h, w = img.shape[:2]
    dh, dw = draw(st.integers(1, 40)), draw(WIDTHS)
    mx = rng.uniform(-4, w + 4, (dh, dw)).astype(np.float32)
    my = rng.uniform(-4, h + 4, (dh, dw)).astype(np.float32)
    if draw(st.booleans()):  # half-pixel positions: the rounding ties
        mx, my = np.round(mx * 2) / 2, np.round(my * 2) / 2
    map2: Any
    if kind == "xy":
        map1, map2 = np.stack([mx, my], axis=-1), None
    elif kind == "x and y":
        map1, map2 = mx, my
    elif kind == "relative":
        yy, xx = np.mgrid[0:dh, 0:dw]
        map1, map2 = (mx - xx).astype(np.float32), (my - yy).astype(np.float32)
        inter |= cvg.WARP_RELATIVE_MAP
    else:
        map1, map2 = cvg.convertMaps(mx, my, cvg.CV_16SC2, nninterpolation=kind != "fixed")
    kwargs: dict[str, Any] = {"borderMode": border}
    if border == cvg.BORDER_CONSTANT:
        kwargs["borderValue"] = _border_value(rng, img)
    if border == cvg.BORDER_TRANSPARENT:
        shape = (dh, dw, *img.shape[2:])
        kwargs["dst"] = make_image(shape, img.dtype, "uniform", int(rng.integers(2**31)))
    return Case((img, map1, map2, inter), kwargs, label=kind)


@st.composite
def _convert_maps_cases(draw: st.DrawFn) -> Case:
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    h, w = draw(st.integers(1, 20)), draw(st.integers(1, 40))
    mx = rng.uniform(-300, 300, (h, w)).astype(np.float32)
    my = rng.uniform(-300, 300, (h, w)).astype(np.float32)
    if draw(st.booleans()):
        mx, my = np.round(mx * 64) / 64, np.round(my * 64) / 64
    source = draw(st.sampled_from(["planes", "xy", "fixed"]))
    if source == "fixed":
        m1, m2 = cvg.convertMaps(mx, my, cvg.CV_16SC2)
        target = draw(st.sampled_from([cvg.CV_32FC1, cvg.CV_32FC2]))
        return Case((m1, m2, target))
    m1, m2 = (mx, my) if source == "planes" else (np.stack([mx, my], axis=-1), None)
    target = draw(st.sampled_from([cvg.CV_16SC2, cvg.CV_32FC1, cvg.CV_32FC2]))
    return Case((m1, m2, target), {"nninterpolation": draw(st.booleans())})


@st.composite
def _rotation_matrix_cases(draw: st.DrawFn) -> Case:
    center = (draw(st.floats(-500, 500)), draw(st.floats(-500, 500)))
    angle = draw(st.sampled_from([0.0, 90.0, 180.0, -90.0, 45.0]) | st.floats(-720, 720))
    return Case((center, angle, draw(st.floats(0.01, 10))))


def _points_cases(n: int) -> Any:
    @st.composite
    def build(draw: st.DrawFn) -> Case:
        rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
        src = rng.uniform(-100, 500, (n, 2)).astype(np.float32)
        if draw(st.booleans()):
            dst = rng.uniform(-100, 500, (n, 2)).astype(np.float32)
        else:  # a mild change of the source points
            dst = (src + rng.uniform(-20, 20, (n, 2))).astype(np.float32)
        return Case((src, dst))

    return build


@st.composite
def _invert_cases(draw: st.DrawFn, dtype: str) -> Case:
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    m = _matrix(rng, draw(st.sampled_from(KINDS)), 40, 30)
    if draw(st.integers(0, 9)) == 0:
        m[:, :2] = 0.0  # singular: OpenCV returns zeros
    return Case((m.astype(dtype),))


def _dihedral_cases(codes: list[int]) -> Any:
    return lambda: st.tuples(
        images(dtypes=_ALL_DEPTHS, channels=(1, 2, 3, 4)),
        st.sampled_from(codes),
    ).map(lambda t: Case(t))


def _no_ipp(name: str) -> Any:
    return partial(getattr(cvg, name), ipp=False)


def _bench_affine(image: np.ndarray) -> Case:
    h, w = image.shape[:2]
    m = cvg.getRotationMatrix2D(((w - 1) / 2, (h - 1) / 2), 17.0, 1.1)
    return Case((image, m, (w, h)))


def _bench_perspective(image: np.ndarray) -> Case:
    case = _bench_affine(image)
    m = np.vstack([case.args[1], [1e-5, -2e-5, 1.0]])
    return Case((image, m, case.args[2]))


def _cubic_ref_cases(kind: str) -> Any:
    """INTER_CUBIC cases of OpenCV's scalar reference routine: 2 channels of every
    depth and float64 with 1, 3 or 4 channels."""
    if kind == "remap":
        maps = ("xy", "x and y", "relative", "fixed")
        return remap_cases(dtypes=_ALL_DEPTHS, channels=(2,), inters=(2,), maps=maps) | (
            remap_cases(dtypes=("float64",), channels=(1, 3, 4), inters=(2,), maps=maps)
        )
    return warp_cases(kind, dtypes=_ALL_DEPTHS, channels=(2,), inters=(2,)) | warp_cases(
        kind, dtypes=("float64",), channels=(1, 3, 4), inters=(2,)
    )


def _no_ipp_entry(name: str, cases: Any, **kw: Any) -> Entry:
    """A warp with IPP off on both sides, writing into an optional ``dst``."""
    return Entry(
        name, "opencv", _no_ipp(name), "cv2." + name, cases, ipp=False, outputs=("dst",), **kw
    )


_IPP_BORDERS = (0, 1)
_REASON_IPP = (
    "OpenCV's default routes these cases to Intel IPP, whose arithmetic is not public; "
    "cvref follows the model measured in spec/geometry-warps.md section 4 (float64 "
    "coordinates; nearest rounds half up; uint8/uint16 bilinear rounds a float32 "
    "coordinate, half up for REPLICATE with an axis-aligned matrix). "
)

register(
    # --- exact, IPP off --------------------------------------------------------------
    _no_ipp_entry(
        "warpAffine",
        lambda: warp_cases("affine"),
        variant="opencv-ipp-off",
        bench=Bench(_bench_affine, reference="cv2.warpAffine"),
    ),
    _no_ipp_entry(
        "warpAffine",
        lambda: (
            warp_cases(
                "affine",
                dtypes=_ALL_DEPTHS,
                channels=(2, 5),
                inters=(0, 1),
            )
            | warp_cases("affine", dtypes=("float64",), channels=(1, 3), inters=(0, 1))
            | warp_cases("affine", inters=(4,), dtypes=_ALL_DEPTHS)
        ),
        variant="opencv-legacy",
    ),
    _no_ipp_entry(
        "warpPerspective",
        lambda: warp_cases("perspective"),
        variant="opencv-ipp-off",
        bench=Bench(_bench_perspective, reference="cv2.warpPerspective"),
    ),
    _no_ipp_entry(
        "warpPerspective",
        lambda: (
            warp_cases(
                "perspective",
                dtypes=_ALL_DEPTHS,
                channels=(2, 5),
                inters=(0, 1),
            )
            | warp_cases("perspective", inters=(4,))
            # nearest on exact .5 ties (90-degree rotations, 2x scaling): not reproduced
        ).filter(lambda c: c.kwargs["flags"] & 7 != 0 or c.label in ("random", "translation")),
        variant="opencv-legacy",
    ),
    opencv_entry(
        "remap",
        lambda: (
            remap_cases()
            | remap_cases(
                dtypes=_ALL_DEPTHS,
                channels=(2, 5),
                inters=(0, 1),
                maps=("xy", "x and y", "fixed"),
            )
            | remap_cases(inters=(4,), maps=("xy", "fixed"))
            # not reproduced: INTER_CUBIC from a source with a side of 1 and BORDER_CONSTANT
            # writes the exact border value on some pixels where cvref sums it (1 ulp)
        ).filter(lambda c: not (c.args[3] & 7 == 2 and min(c.args[0].shape[:2]) == 1)),
        outputs=("dst",),
    ),
    _no_ipp_entry("warpAffine", lambda: _cubic_ref_cases("affine"), variant="opencv-cubic-ref"),
    _no_ipp_entry(
        "warpPerspective", lambda: _cubic_ref_cases("perspective"), variant="opencv-cubic-ref"
    ),
    opencv_entry(
        "remap",
        lambda: _cubic_ref_cases("remap"),
        variant="opencv-cubic-ref",
        outputs=("dst",),
    ),
    opencv_entry("convertMaps", _convert_maps_cases),
    opencv_entry("getRotationMatrix2D", _rotation_matrix_cases),
    opencv_entry("getAffineTransform", _points_cases(3)),
    opencv_entry("getPerspectiveTransform", _points_cases(4)),
    opencv_entry("invertAffineTransform", lambda: _invert_cases("float64")),
    opencv_entry(
        "invertAffineTransform",
        lambda: _invert_cases("float32"),
        variant="opencv-float32",
        tier=Close(rtol=1.2e-5, atol=0),
        reason="float32 matrices: OpenCV inverts with its soft-float routines in an order "
        "not pinned down; cvref inverts in double and rounds once. Measured on 300 random "
        "matrices: relative |d| <= 8.9e-6 (a few float32 ulps)",
        compat=None,
    ),
    opencv_entry("rotate", _dihedral_cases([0, 1, 2])),
    opencv_entry("flip", _dihedral_cases([0, 1, -1, 3, -2])),
)

register(
    # --- OpenCV's default (IPP on): the cases IPP takes ------------------------------
    opencv_entry(
        "warpAffine",
        lambda: warp_cases("affine", dtypes=("uint8", "uint16"), inters=(1,), borders=_IPP_BORDERS),
        tier=Lsb(1, 0.005),
        reason=_REASON_IPP + "uint8/uint16 bilinear, measured over 400 cases: 0.22% of "
        "values differ, by one",
    ),
    opencv_entry(
        "warpAffine",
        lambda: warp_cases("affine", dtypes=("uint8", "uint16"), inters=(0,), borders=_IPP_BORDERS),
        variant="opencv-ipp-nearest",
        tier=Lsb(65535, 0.01),
        reason=_REASON_IPP + "nearest: where a position falls exactly on .5 (90/180-degree "
        "rotations, 2x and 0.5x scalings) IPP's own rounding errors pick the pixel, so a "
        "neighbour (any value) is taken. Measured over 400 cases: 0.33% of values differ",
        compat=None,
    ),
    opencv_entry(
        "warpAffine",
        lambda: warp_cases("affine", dtypes=("float32",), inters=(0, 1), borders=_IPP_BORDERS),
        variant="opencv-ipp-float32",
        tier=Close(rtol=0, atol=1.0),
        reason=_REASON_IPP + "float32 (images in [0, 1]): bilinear within 1.2e-7 except "
        "where nearest picks the neighbour of an exact .5 tie (then the full range). "
        "Measured over 400 cases: 0.30% of values differ",
        compat=None,
    ),
    opencv_entry(
        "warpPerspective",
        lambda: warp_cases(
            "perspective", dtypes=("uint8", "uint16"), inters=(1,), borders=_IPP_BORDERS
        ),
        tier=Lsb(1, 0.005),
        reason=_REASON_IPP + "uint8/uint16 bilinear, measured over 400 cases: 0.085% of "
        "values differ, by one",
    ),
    opencv_entry(
        "warpPerspective",
        lambda: (
            warp_cases("perspective", dtypes=("float32",), inters=(1,), borders=_IPP_BORDERS)
            | warp_cases(
                "perspective", dtypes=("float32",), channels=(1,), inters=(0,), borders=_IPP_BORDERS
            )
        ),
        variant="opencv-ipp-float32",
        tier=Close(rtol=0, atol=1.0),
        reason=_REASON_IPP + "float32 (images in [0, 1]): bilinear within 1.2e-7, the "
        "32F C1 nearest ties as for warpAffine. Measured over 400 cases: 2.3% of values differ",
        compat=None,
    ),
)
