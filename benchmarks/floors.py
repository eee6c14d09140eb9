"""How close can NumPy get?  Lower bounds for the speed targets cvref does not meet.

Not cvref code: each ``floor_*`` function is the leanest NumPy formulation of an
op that we could write (no validation, no border handling where it says so, the
arithmetic named in its docstring, cvref's band sizes and ufunc buffer), timed side
by side with OpenCV single-threaded and scikit-image in one process, with the same
warmed sampling as ``cvref bench``. If even the floor misses a target, the target is
out of reach for a NumPy implementation under that arithmetic, whatever the code
around it (a floor is a lower bound on our time, not a proof for every formulation).

Run::

    .venv/bin/python benchmarks/floors.py --out benchmarks/results/<folder>

and read ``floors.md``. The targets are those of issues 4 (colour) and 5 (geometry).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import skimage.color
import skimage.transform

import cvref.color
import cvref.geometry
from cvref.conformance._bench import _sample
from cvref.geometry._sampling import small_ufunc_buffer

H, W = 1080, 1920
BAND = 1 << 14


# --- colour -------------------------------------------------------------------------


def floor_gray_u8_exact(img: np.ndarray) -> np.ndarray:
    """Exact BT.601 luma of uint8 RGB, rounded half to even: an integer weighted sum
    in float32 (exact below 2^24) by a banded BLAS product, one division, rint."""
    flat = img.reshape(-1, 3)
    out = np.empty(flat.shape[0], np.uint8)
    w = np.array([299.0, 587.0, 114.0], np.float32)
    buf = np.empty((BAND, 3), np.float32)
    y = np.empty(BAND, np.float32)
    for s in range(0, flat.shape[0], BAND):
        n = min(BAND, flat.shape[0] - s)
        np.copyto(buf[:n], flat[s : s + n])
        np.matmul(buf[:n], w, out=y[:n])
        y[:n] /= np.float32(1000)
        np.rint(y[:n], out=out[s : s + n], casting="unsafe")
    return out.reshape(img.shape[:2])


def floor_gray_any_pass(img: np.ndarray) -> np.ndarray:
    """Not a gray conversion: one strided copy of the G channel, the least any NumPy
    pass over interleaved RGB costs to produce a one-channel image."""
    out = np.empty(img.shape[:2], img.dtype)
    np.copyto(out, img[..., 1])
    return out


def floor_gray_f32_float32(img: np.ndarray) -> np.ndarray:
    """float32 arithmetic: one float32 matrix-vector product (scikit-image's own
    formulation, rounding as the BLAS kernel does)."""
    return img @ np.array([0.299, 0.587, 0.114], np.float32)


def floor_gray_f32_float64(img: np.ndarray) -> np.ndarray:
    """float64 arithmetic (the numerical policy): banded widening to float64, a
    float64 matrix-vector product, one rounding to float32."""
    flat = img.reshape(-1, 3)
    out = np.empty(flat.shape[0], np.float32)
    w = np.array([0.299, 0.587, 0.114])
    buf = np.empty((BAND, 3))
    y = np.empty(BAND)
    for s in range(0, flat.shape[0], BAND):
        n = min(BAND, flat.shape[0] - s)
        np.copyto(buf[:n], flat[s : s + n])
        np.matmul(buf[:n], w, out=y[:n])
        np.copyto(out[s : s + n], y[:n], casting="same_kind")
    return out.reshape(img.shape[:2])


# --- geometry -----------------------------------------------------------------------


def _affine_rows(inv: np.ndarray, r0: int, r1: int, sx: np.ndarray, sy: np.ndarray) -> None:
    xs = np.arange(W, dtype=np.float64)
    ys = np.arange(r0, r1, dtype=np.float64)[:, None]
    np.add(inv[0, 0] * xs, inv[0, 1] * ys + inv[0, 2], out=sx.reshape(r1 - r0, W))
    np.add(inv[1, 0] * xs, inv[1, 1] * ys + inv[1, 2], out=sy.reshape(r1 - r0, W))


def _padded(img: np.ndarray) -> tuple[np.ndarray, int, np.ndarray, int, int]:
    """The zero-padded source (flat, row length), the output and the band rows / pixels."""
    pad = np.zeros((H + 2, W + 2), np.uint8)
    pad[1:-1, 1:-1] = img
    step = max(1, BAND // W)
    return pad.ravel(), W + 2, np.empty((H, W), np.uint8), step, step * W


@small_ufunc_buffer()
def floor_warp_bilinear_u8(img: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """uint8 gray bilinear warpAffine: float64 coordinates, float32 weights and blend,
    a zero-padded source and clamped coordinates instead of any border logic."""
    inv = cv2.invertAffineTransform(matrix)
    flat, pw, out, step, n = _padded(img)
    sx, sy, t = np.empty(n), np.empty(n), np.empty(n)
    fx, fy = np.empty(n, np.float32), np.empty(n, np.float32)
    idx, raw = np.empty(n, np.intp), np.empty(n, np.uint8)
    taps = [np.empty(n, np.float32) for _ in range(4)]
    for r0 in range(0, H, step):
        r1 = min(H, r0 + step)
        m = (r1 - r0) * W
        _affine_rows(inv, r0, r1, sx[:m], sy[:m])
        np.clip(sx[:m], -1, W, out=sx[:m])
        np.clip(sy[:m], -1, H, out=sy[:m])
        sx[:m] += 1
        sy[:m] += 1
        np.floor(sx[:m], out=t[:m])
        np.subtract(sx[:m], t[:m], out=fx[:m], casting="same_kind")
        np.floor(sy[:m], out=sx[:m])
        np.subtract(sy[:m], sx[:m], out=fy[:m], casting="same_kind")
        sx[:m] *= pw
        t[:m] += sx[:m]
        np.copyto(idx[:m], t[:m], casting="unsafe")
        a, b, c, d = (p[:m] for p in taps)
        for p, off in ((a, 0), (b, 1), (c, pw), (d, pw + 1)):
            np.take(flat[off:], idx[:m], out=raw[:m], mode="clip")
            np.copyto(p, raw[:m])
        b -= a
        b *= fx[:m]
        b += a
        d -= c
        d *= fx[:m]
        d += c
        d -= b
        d *= fy[:m]
        d += b
        np.rint(d, out=out[r0:r1].reshape(-1), casting="unsafe")
    return out


@small_ufunc_buffer()
def floor_warp_nearest_u8(img: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """uint8 gray nearest warpAffine: float64 coordinates rounded, a zero-padded source
    and clamped coordinates instead of any border logic, one gather."""
    inv = cv2.invertAffineTransform(matrix)
    flat, pw, out, step, n = _padded(img)
    sx, sy, idx = np.empty(n), np.empty(n), np.empty(n, np.intp)
    for r0 in range(0, H, step):
        r1 = min(H, r0 + step)
        m = (r1 - r0) * W
        _affine_rows(inv, r0, r1, sx[:m], sy[:m])
        np.rint(sx[:m], out=sx[:m])
        np.rint(sy[:m], out=sy[:m])
        np.clip(sx[:m], -1, W, out=sx[:m])
        np.clip(sy[:m], -1, H, out=sy[:m])
        sy[:m] += 1
        sy[:m] *= pw
        sy[:m] += sx[:m]
        np.copyto(idx[:m], sy[:m], casting="unsafe")
        np.take(flat[1:], idx[:m], out=out[r0:r1].reshape(-1), mode="clip")
    return out


@small_ufunc_buffer()
def floor_resize_f32(img: np.ndarray, rows: int, cols: int) -> np.ndarray:
    """float32 gray bilinear resize (half-pixel centres, replicated edges), separable,
    float32 weights and sums, rows first."""

    def axis(n_src: int, n_dst: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        f = (np.arange(n_dst) + 0.5) * (n_src / n_dst) - 0.5
        f0 = np.floor(f)
        t = (f - f0).astype(np.float32)
        i0 = np.clip(f0, 0, n_src - 1).astype(np.intp)
        i1 = np.clip(f0 + 1, 0, n_src - 1).astype(np.intp)
        return i0, i1, t

    y0, y1, ty = axis(img.shape[0], rows)
    x0, x1, tx = axis(img.shape[1], cols)
    out = np.empty((rows, cols), np.float32)
    step = max(1, BAND // img.shape[1])
    top = np.empty((step, img.shape[1]), np.float32)
    band = np.empty_like(top)
    left = np.empty((step, cols), np.float32)
    right = np.empty_like(left)
    for r0 in range(0, rows, step):
        r1 = min(rows, r0 + step)
        k = r1 - r0
        np.take(img, y0[r0:r1], axis=0, out=top[:k], mode="clip")
        np.take(img, y1[r0:r1], axis=0, out=band[:k], mode="clip")
        band[:k] -= top[:k]
        band[:k] *= ty[r0:r1, None]
        band[:k] += top[:k]
        np.take(band[:k], x0, axis=1, out=left[:k], mode="clip")
        np.take(band[:k], x1, axis=1, out=right[:k], mode="clip")
        right[:k] -= left[:k]
        right[:k] *= tx
        np.add(right[:k], left[:k], out=out[r0:r1])
    return out


# --- the run ------------------------------------------------------------------------


def cases() -> list[tuple[str, str, float, dict[str, Callable[[], Any]]]]:
    """(op, target, target ratio, contenders): "cv2 1T" is the reference of the ratios."""
    rng = np.random.default_rng(0)
    rgb8 = (rng.random((H, W, 3)) * 256).astype(np.uint8)
    rgb32 = rng.random((H, W, 3), dtype=np.float32)
    gray8 = (rng.random((H, W)) * 256).astype(np.uint8)
    gray32 = rng.random((H, W), dtype=np.float32)
    m = cv2.getRotationMatrix2D((W / 2, H / 2), 17.0, 0.9)
    cv = cv2.cvtColor
    return [
        (
            "RGB->gray uint8",
            "within 3x of cv2 1T",
            3.0,
            {
                "cv2 1T": lambda: cv(rgb8, cv2.COLOR_RGB2GRAY),
                "cvref core": lambda: cvref.color.rgb_to_gray(rgb8),
                "floor: exact, float32 BLAS": lambda: floor_gray_u8_exact(rgb8),
                "floor: any one-channel pass": lambda: floor_gray_any_pass(rgb8),
            },
        ),
        (
            "RGB->gray float32",
            "within 3x of cv2 1T, faster than skimage",
            3.0,
            {
                "cv2 1T": lambda: cv(rgb32, cv2.COLOR_RGB2GRAY),
                "skimage": lambda: skimage.color.rgb2gray(rgb32),
                "cvref core": lambda: cvref.color.rgb_to_gray(rgb32),
                "floor: float64 arithmetic": lambda: floor_gray_f32_float64(rgb32),
                "floor: float32 arithmetic": lambda: floor_gray_f32_float32(rgb32),
            },
        ),
        (
            "warpAffine bilinear uint8 gray",
            "within 5x of cv2 1T",
            5.0,
            {
                "cv2 1T": lambda: cv2.warpAffine(gray8, m, (W, H), flags=cv2.INTER_LINEAR),
                "cvref core": lambda: cvref.geometry.warp_affine(gray8, m),
                "floor: float32 blend, no borders": lambda: floor_warp_bilinear_u8(gray8, m),
            },
        ),
        (
            "warpAffine nearest uint8 gray",
            "within 5x of cv2 1T",
            5.0,
            {
                "cv2 1T": lambda: cv2.warpAffine(gray8, m, (W, H), flags=cv2.INTER_NEAREST),
                "cvref core": lambda: cvref.geometry.warp_affine(gray8, m, interpolation="nearest"),
                "floor: no borders": lambda: floor_warp_nearest_u8(gray8, m),
            },
        ),
        (
            "resize bilinear float32 gray to 1280x720",
            "within 5x of cv2 1T",
            5.0,
            {
                "cv2 1T": lambda: cv2.resize(gray32, (1280, 720), interpolation=cv2.INTER_LINEAR),
                "skimage": lambda: skimage.transform.resize(
                    gray32, (720, 1280), order=1, mode="edge", anti_aliasing=False
                ),
                "cvref core": lambda: cvref.geometry.resize(gray32, (720, 1280)),
                "floor: float32 arithmetic": lambda: floor_resize_f32(gray32, 720, 1280),
            },
        ),
    ]


def _verdict(name: str, ratio: float, limit: float) -> str:
    """Whether a cvref-side contender meets the ratio target (blank for the oracles)."""
    if name != "cvref core" and not name.startswith("floor"):
        return ""
    if "any one-channel pass" in name:
        return "(not the op)"
    return "meets" if ratio <= limit else "misses"


def write_report(out: Path, meta: dict[str, Any], rows: list[dict[str, Any]]) -> None:
    """``floors.json`` (every number) and ``floors.md`` (the table) in `out`."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "floors.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1))
    lines = [
        "# NumPy floors for the unmet speed targets",
        "",
        f"1920x1080, medians of {meta['repeats']} warmed samples, interleaved; "
        f"ratio = time / cv2 single-threaded (IPP {'on' if meta['ipp'] else 'off'}); "
        "`vs skimage` = time / scikit-image's where it has the op.",
        f"numpy {meta['numpy']}, OpenCV {meta['opencv']}, Python {meta['python']}, "
        f"{meta['cpu_count']} cores.",
        "",
        "`max |d|` and `differing` compare each contender's output with the cvref core's "
        "(the floors skip border handling, so warps can differ near the image edges).",
        "",
        "| op | target | contender | ms | ratio to cv2 1T | vs skimage | ratio target met? | "
        "max abs d vs core | differing |",
        "|---|---|---|---:|---:|---:|---|---:|---:|",
    ]
    for r in rows:
        sk = "" if r["vs_skimage"] is None else f"{r['vs_skimage']:.2f}"
        lines.append(
            f"| {r['op']} | {r['target']} | {r['contender']} | {r['median_ms']:.3f} | "
            f"{r['ratio_cv2_1T']:.2f} | {sk} | {r['verdict']} | {r['max_d_vs_core']:.3g} | "
            f"{r['frac_differing_vs_core']:.2%} |"
        )
    (out / "floors.md").write_text("\n".join(lines) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    cv2.setNumThreads(1)
    rows = []
    for op, target, limit, contenders in cases():
        samples: dict[str, list[float]] = {name: [] for name in contenders}
        for _ in range(args.repeats):  # interleaved, each sample warmed
            for name, fn in contenders.items():
                samples[name].append(_sample(fn, 0.05, 0.02) * 1e3)
        med = {name: float(np.median(v)) for name, v in samples.items()}
        core = np.asarray(contenders["cvref core"](), np.float64)
        for name, ms in med.items():
            d = np.abs(np.asarray(contenders[name](), np.float64) - core)
            rows.append(
                {
                    "op": op,
                    "target": target,
                    "contender": name,
                    "median_ms": ms,
                    "ratio_cv2_1T": ms / med["cv2 1T"],
                    "vs_skimage": ms / med["skimage"] if "skimage" in med else None,
                    "verdict": _verdict(name, ms / med["cv2 1T"], limit),
                    "max_d_vs_core": float(np.nanmax(d)),
                    "frac_differing_vs_core": float(np.mean(~(d == 0))),
                }
            )
            print(f"{op:42s} {name:34s} {ms:8.3f} ms {rows[-1]['ratio_cv2_1T']:6.2f}x")
    meta = {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "opencv": cv2.__version__,
        "ipp": cv2.ipp.useIPP(),
        "cpu_count": os.cpu_count(),
        "repeats": args.repeats,
    }
    write_report(args.out, meta, rows)


if __name__ == "__main__":
    main()
