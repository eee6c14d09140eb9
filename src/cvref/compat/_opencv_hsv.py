"""``cv2.cvtColor`` for the HSV and HLS codes, forward and inverse, 8-bit and float32.

OpenCV computes these conversions with a vector body and a scalar tail per row, and
the two do not always use the same arithmetic, so some results depend on a pixel's
column and on the row width W. Every rule below was measured on OpenCV 5.1 (AVX-512)
with black-box probes (``docs/oracle-notes/opencv-hsv-hls.md``). ``f32`` is one
float32 operation, ``fma`` a fused multiply-add (one rounding), hue ranges are 180
(``HSV``, ``HLS``) or 256 forward / 255 inverse (``*_FULL``) for 8-bit data; float32
hue is always in degrees.

Forward, RGB -> HSV or HLS

- 8-bit HSV: integer arithmetic with 12-bit reciprocal tables ``sdiv[i] =
  round(255 * 4096 / i)`` and ``hdiv[i] = round(hue_range * 4096 / (6 i))``:
  ``S = (d sdiv[V] + 2048) >> 12``, ``H = (h' hdiv[d] + 2048) >> 12`` plus the hue
  range if negative, where ``h' = G - B``, ``B - R + 2d`` or ``R - G + 4d`` as R, G or
  B is the maximum (R first). Exact at every width.
- float32 (both hue ranges): ``V = max``, ``d = V - min``, ``S = d / (|V| + eps)``
  (HSV, so S never reaches 1), ``L = (max + min) * 0.5`` and ``S = d / (max + min)``
  or ``d / (2 - (max + min))`` (HLS), ``H = fma(h'', r, offset)`` with ``h'' = G - B,
  B - R, R - G``, offsets 0 (360 when R is the maximum and G < B), 120, 240 and
  ``r = 60 / (d + eps)`` (HSV) or ``60 / d`` (HLS; H = S = 0 unless d > eps). Rows
  narrower than 16 take the scalar kernel: the offset 360 is a separate addition to
  negative hues, and the upper HLS saturation divides by ``(2 - max) - min``.
- 8-bit HLS: the float32 kernel on ``x * f32(1/255)`` (the vector kernel for columns
  below ``16 (W // 16)``, the scalar one for the rest), then
  ``H = round(f32(H f32(hue_range / 360)))``, ``L = round(L 255)``,
  ``S = round(S 255)``. With IPP (OpenCV's default) ``HLS_FULL`` takes an integer
  kernel instead: ``L = (max + min + 1) >> 1`` and ``S = round_half_up(255 d / den)``
  with ``den = max + min`` or ``510 - (max + min)`` are exact; its hue is
  approximated by ``floor(fma(h'', 42.5 / d, offset) + 0.5)`` (offsets 0, 85, 170,
  +255 if negative) and differs by one level on 0.0083% of colours.

Inverse, HSV or HLS -> RGB

A float32 core with ``hh = f32(H f32(6 / hue_range))``, a sector and a fraction f,
and four candidate values per sector: HSV ``{v, v (1 - s), v fma(-s, f, 1),
v fma(-s, 1 - f, 1)}``; HLS (vector) ``d = l s`` or ``s - l s`` (l above 0.5),
``{l + d, l - d, fma(-2d, f, l + d), fma(2d, f, l - d)}``; HLS (scalar) ``p2 = l (1 +
s)`` or ``fma(-l, s, l + s)``, ``p1 = 2l - p2``, ``{p2, p1, fma(p2 - p1, 1 - f, p1),
fma(p2 - p1, f, p1)}``. The vector core takes the sector as ``trunc(hh)`` (a
negative sector index picks sector 0), the scalar core as ``floor(hh) mod 6``.

- float32: hue range 360 for both codes; the vector core when W >= 16, the scalar
  one otherwise.
- 8-bit: ``s = S f32(1/255)``, ``v = V f32(1/255)`` (HLS likewise), output
  ``f32(x 255)``. HSV truncates it in columns below ``64 (W // 64)`` and rounds in
  the rest (both cores agree there since H >= 0); HLS takes the vector core for
  columns below ``16 (W // 16)``, the scalar one after, and always rounds. With IPP
  (the default) the ``_FULL`` inverses run through IPP: cvref rounds everywhere
  (HSV: 89 of 2^24 inputs differ by one level; HLS: columns past ``8 (W // 8)``
  truncate instead, which OpenCV does on about 99.4% of them).

NaN and infinity in float32 input are rejected with ValueError: OpenCV's min/max
drop NaN in an operand order that was not probed.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from cvref._core.bands import map_rows
from cvref._core.errors import ShapeError
from cvref._core.fma import fma32

__all__ = ["FORWARD", "INVERSE", "cvt_hexcone"]

#: code -> (model, BGR-ordered, FULL hue range)
FORWARD = {
    40: ("hsv", True, False),
    41: ("hsv", False, False),
    66: ("hsv", True, True),
    67: ("hsv", False, True),
    52: ("hls", True, False),
    53: ("hls", False, False),
    68: ("hls", True, True),
    69: ("hls", False, True),
}
INVERSE = {
    54: ("hsv", True, False),
    55: ("hsv", False, False),
    70: ("hsv", True, True),
    71: ("hsv", False, True),
    60: ("hls", True, False),
    61: ("hls", False, False),
    72: ("hls", True, True),
    73: ("hls", False, True),
}
# (b, g, r) indices into the four candidate values, per sector
_SECTORS = np.array([(1, 3, 0), (1, 0, 2), (3, 0, 1), (0, 2, 1), (0, 1, 3), (2, 1, 0)])
_f = np.float32
_EPS = _f(np.finfo(np.float32).eps)
_BYTE = _f(1 / 255)


def cvt_hexcone(img: NDArray, code: int, dst_cn: int, ipp: bool) -> NDArray:
    """Convert a validated, non-empty image for one of the HSV/HLS codes."""
    model, bgr, full = FORWARD[code] if code in FORWARD else INVERSE[code]
    n = 1 if img.ndim == 2 else img.shape[-1]
    if img.dtype not in (np.uint8, np.float32):
        raise TypeError(f"cvtColor code {code} takes uint8 or float32, got {img.dtype}")
    if img.dtype == np.float32 and not np.isfinite(img).all():
        raise ValueError(
            f"src holds NaN or infinity: cvtColor code {code} is not emulated for them "
            "(OpenCV's min/max drop NaN in an operand order cvref does not reproduce)"
        )
    if code in FORWARD:
        if n not in (3, 4):
            raise ShapeError(f"cvtColor code {code} needs a 3- or 4-channel src, got {img.shape}")
        order = (2, 1, 0) if bgr else (0, 1, 2)

        def forward(rows: NDArray) -> NDArray:
            return _forward(tuple(rows[..., i] for i in order), rows, model, full, ipp)

        return map_rows(img, forward, shape=(*img.shape[:2], 3), raw=True)
    if n != 3:
        raise ShapeError(f"cvtColor code {code} needs a 3-channel src, got shape {img.shape}")
    if dst_cn not in (0, 3, 4):
        raise ValueError(f"dstCn must be 0, 3 or 4 for cvtColor code {code}, got {dst_cn}")

    def inverse(rows: NDArray) -> NDArray:
        r, g, b = _inverse(rows, model, full, ipp)
        planes = [b, g, r] if bgr else [r, g, b]
        if dst_cn == 4:
            planes.append(np.full(r.shape, 255 if img.dtype == np.uint8 else 1, img.dtype))
        return np.stack(planes, axis=-1)

    return map_rows(img, inverse, shape=(*img.shape[:2], 4 if dst_cn == 4 else 3), raw=True)


def _forward(planes: tuple[NDArray, ...], img: NDArray, model: str, full: bool, ipp: bool):
    width = img.shape[1]
    if img.dtype == np.float32:
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.stack(_hexcone32(*planes, model == "hls", scalar=width < 16), axis=-1)
    if model == "hsv":
        return _hsv8(*planes, 256 if full else 180)
    if full and ipp:
        return _hls8_ipp(*planes)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = [p.astype(np.float32) * _BYTE for p in planes]
        h, light, s = _hexcone32(*x, True)
        tail = 16 * (width // 16)
        if tail < width:
            th, tl, ts = _hexcone32(*(p[:, tail:] for p in x), True, scalar=True)
            h[:, tail:], light[:, tail:], s[:, tail:] = th, tl, ts
    hue = h * _f((256 if full else 180) / 360)
    out = np.stack([hue, light * _f(255), s * _f(255)], axis=-1)
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def _hsv8(r: NDArray, g: NDArray, b: NDArray, hue_range: int) -> NDArray:
    """OpenCV's 8-bit RGB -> HSV: 12-bit reciprocal tables, rounding half up."""
    r, g, b = (p.astype(np.int32) for p in (r, g, b))
    v = np.maximum(np.maximum(r, g), b)
    d = v - np.minimum(np.minimum(r, g), b)
    sdiv, hdiv = _tables(hue_range)
    s = (d * sdiv[v] + 2048) >> 12
    pre = np.where(v == r, g - b, np.where(v == g, b - r + 2 * d, r - g + 4 * d))
    h = (pre * hdiv[d] + 2048) >> 12
    h = np.where(h < 0, h + hue_range, h)
    return np.clip(np.stack([h, s, v], axis=-1), 0, 255).astype(np.uint8)


def _tables(hue_range: int) -> tuple[NDArray, NDArray]:
    i = np.arange(1, 256)
    sdiv = np.concatenate([[0], np.rint(255 * 4096 / i)]).astype(np.int32)
    hdiv = np.concatenate([[0], np.rint(hue_range * 4096 / (6 * i))]).astype(np.int32)
    return sdiv, hdiv


def _hls8_ipp(r: NDArray, g: NDArray, b: NDArray) -> NDArray:
    """IPP's 8-bit RGB -> HLS_FULL: exact L and S, hue within one level."""
    r, g, b = (p.astype(np.int32) for p in (r, g, b))
    vmax = np.maximum(np.maximum(r, g), b)
    vmin = np.minimum(np.minimum(r, g), b)
    d, total = vmax - vmin, vmax + vmin
    light = (total + 1) >> 1
    den = np.where(total <= 255, total, 510 - total)
    s = np.where(d == 0, 0, (510 * d + den) // np.maximum(2 * den, 1))
    pre = np.where(vmax == r, g - b, np.where(vmax == g, b - r, r - g)).astype(np.float32)
    off = np.where(vmax == r, 0, np.where(vmax == g, 85, 170)).astype(np.float32)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = fma32(pre, _f(42.5) / d.astype(np.float32), off)
    h = np.where(h < 0, h + _f(255), h)
    h = np.where(d == 0, 0, np.floor(h + _f(0.5)))
    return np.clip(np.stack([h, light, s], axis=-1), 0, 255).astype(np.uint8)


def _hexcone32(
    r: NDArray, g: NDArray, b: NDArray, hls: bool, scalar: bool = False
) -> tuple[NDArray, NDArray, NDArray]:
    """OpenCV's float32 RGB -> HSV (H, S, V) or HLS (H, L, S); hue in degrees."""
    v = np.maximum(np.maximum(r, g), b)
    vmin = np.minimum(np.minimum(r, g), b)
    d = v - vmin
    pre = np.where(v == r, g - b, np.where(v == g, b - r, r - g))
    if scalar:
        off = np.where(v == r, _f(0), np.where(v == g, _f(120), _f(240)))
    else:
        off = np.where(v == r, np.where(g < b, _f(360), _f(0)), np.where(v == g, _f(120), _f(240)))
    off = off.astype(np.float32)
    h = fma32(pre, _f(60) / (d if hls else d + _EPS), off)
    if scalar:
        h = np.where(h < 0, h + _f(360), h).astype(np.float32)
    if not hls:
        return h, d / (np.abs(v) + _EPS), v
    total = v + vmin
    light = total * _f(0.5)
    upper = d / ((_f(2) - v) - vmin) if scalar else d / (_f(2) - total)
    s = np.where(light < _f(0.5), d / total, upper).astype(np.float32)
    chroma = d > _EPS
    return np.where(chroma, h, _f(0)), light, np.where(chroma, s, _f(0))


def _inverse(img: NDArray, model: str, full: bool, ipp: bool) -> tuple[NDArray, ...]:
    width = img.shape[1]
    if img.dtype == np.float32:
        h, x, y = (img[..., i] for i in range(3))
        with np.errstate(over="ignore", invalid="ignore"):
            return _sectors(h, x, y, 360, model, scalar=width < 16)
    hue_range = 255 if full else 180
    h = img[..., 0].astype(np.float32)
    x, y = (img[..., i].astype(np.float32) * _BYTE for i in (1, 2))
    rgb = np.stack(_sectors(h, x, y, hue_range, model), axis=-1) * _f(255)
    if model == "hsv":
        body = 64 * (width // 64) if not (full and ipp) else 0
        rgb[:, body:] = np.rint(rgb[:, body:])
        rgb = np.trunc(rgb)
    elif full and ipp:
        body = 8 * (width // 8)
        rgb[:, :body] = np.rint(rgb[:, :body])
        rgb = np.trunc(rgb)
    else:
        body = 16 * (width // 16)
        if body < width:
            tail = np.stack(
                _sectors(h[:, body:], x[:, body:], y[:, body:], hue_range, model, scalar=True),
                axis=-1,
            )
            rgb[:, body:] = tail * _f(255)
        rgb = np.rint(rgb)
    rgb = np.clip(rgb, 0, 255).astype(np.uint8)
    return rgb[..., 0], rgb[..., 1], rgb[..., 2]


def _sectors(
    h: NDArray, x: NDArray, y: NDArray, hue_range: int, model: str, scalar: bool = False
) -> tuple[NDArray, NDArray, NDArray]:
    """The shared inverse core: (R, G, B) from H and (S, V) or (L, S), float32."""
    hh = h * _f(6 / hue_range)
    if scalar:
        sector = np.floor(hh)
        frac = hh - sector
        index = np.mod(sector, 6)
    else:
        sector = np.trunc(hh)
        frac = hh - sector
        index = np.fmod(sector, 6)
        index = np.where(index < 0, 0, index)
    index = np.nan_to_num(index).astype(np.intp)
    one = _f(1)
    if model == "hsv":
        s, v = x, y
        tab = (v, v * (one - s), v * fma32(-s, frac, one), v * fma32(-s, one - frac, one))
    elif scalar:
        light, s = x, y
        p2 = np.where(light <= _f(0.5), light * (one + s), fma32(-light, s, light + s))
        p1 = _f(2) * light - p2
        dp = p2 - p1
        tab = (p2, p1, fma32(dp, one - frac, p1), fma32(dp, frac, p1))
    else:
        light, s = x, y
        ls = light * s
        d = np.where(light <= _f(0.5), ls, s - ls)
        p2, p1 = light + d, light - d
        d2 = d + d
        tab = (p2, p1, fma32(-d2, frac, p2), fma32(d2, frac, p1))
    stacked = np.stack(np.broadcast_arrays(*tab))
    picks = _SECTORS[index]  # (..., 3): b, g, r indices
    b, g, r = (np.take_along_axis(stacked, picks[None, ..., k], 0)[0] for k in range(3))
    return r.astype(np.float32), g.astype(np.float32), b.astype(np.float32)
