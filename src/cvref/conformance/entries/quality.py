"""Image quality measures against scikit-image and OpenCV."""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import quality as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close
from cvref.conformance.entries import _opencv_cases as oc
from cvref.conformance.entries._common import SK
from cvref.conformance.strategies import image_pairs


def _pairs(dtypes: tuple[str, ...], **params: st.SearchStrategy[Any]) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        return st.tuples(image_pairs(dtypes=dtypes), st.fixed_dictionaries(params)).map(
            lambda t: Case(t[0], t[1])
        )

    return cases


def _pair_bench(image: np.ndarray) -> Case:
    noisy = np.random.default_rng(2).permutation(image.reshape(-1)).reshape(image.shape)
    return Case((image, noisy))


_data_range = st.one_of(st.none(), st.floats(0.5, 1000.0))

register(
    Entry(
        "mean_squared_error",
        "skimage",
        SK + "mean_squared_error",
        "skimage.metrics.mean_squared_error",
        _pairs(("uint8", "uint16", "float32", "float64")),
        compat="mean_squared_error",
        bench=Bench(_pair_bench),
    ),
    Entry(
        "peak_signal_noise_ratio",
        "skimage",
        SK + "peak_signal_noise_ratio",
        "skimage.metrics.peak_signal_noise_ratio",
        _pairs(("uint8", "uint16", "float32", "float64"), data_range=_data_range),
        compat="peak_signal_noise_ratio",
    ),
    Entry(
        "mse",
        "skimage",
        core.mse,
        "skimage.metrics.mean_squared_error",
        _pairs(("uint8", "uint16", "float64")),
        bench=Bench(_pair_bench),
    ),
    Entry(
        "mse",
        "skimage",
        core.mse,
        "skimage.metrics.mean_squared_error",
        _pairs(("float32",)),
        variant="skimage-float32",
        tier=Close(rtol=1e-6),
        reason="scikit-image subtracts and squares float32 images in float32 (only the mean is "
        "float64); cvref works in float64 throughout: relative differences of float32 rounding",
    ),
    Entry(
        "psnr",
        "skimage",
        lambda a, b: core.psnr(a, b),
        "skimage.metrics.peak_signal_noise_ratio",
        _pairs(("uint8", "uint16", "float64")),
    ),
    Entry(
        "psnr",
        "skimage",
        lambda a, b: core.psnr(a, b),
        "skimage.metrics.peak_signal_noise_ratio",
        _pairs(("float32",)),
        variant="skimage-float32",
        tier=Close(rtol=1e-7, atol=1e-6),
        reason="the float32 squares of scikit-image's MSE (see mse/skimage-float32), seen through "
        "10 log10: an absolute difference in dB of about 4.3 * (relative MSE difference)",
    ),
)


register(
    Entry(
        "PSNR",
        "opencv",
        "cvref.compat.opencv.PSNR",
        "cv2.PSNR",
        lambda: oc.psnr_cases(),
        compat="PSNR",
        bench=Bench(_pair_bench),
    ),
    Entry(
        "PSNR",
        "opencv",
        "cvref.compat.opencv.PSNR",
        "cv2.PSNR",
        lambda: oc.psnr_cases(("float32", "float64")),
        variant="opencv-float",
        compat="PSNR",
        tier=Close(rtol=1e-14),
        reason="OpenCV accumulates float squared differences in SIMD blocks (fused for float64) "
        "in an order not reproduced; cvref sums exactly (math.fsum). The dB values differ in the "
        "last bits (measured 1.4e-14 dB at most); integer images are exact",
    ),
)

register(
    Entry(
        "psnr",
        "opencv",
        lambda a, b, r: core.psnr(a, b, data_range=r),
        "cv2.PSNR",
        lambda: oc.psnr_cases().filter(lambda c: not np.array_equal(c.args[0], c.args[1])),
        tier=Close(rtol=1e-14, atol=1e-12),
        reason="cv2.PSNR adds DBL_EPSILON to sqrt(MSE) and uses 20 log10(R / rmse); cvref uses "
        "10 log10(R^2 / MSE): last-bit differences (measured 3.4e-16 relative; near 0 dB, where "
        "a relative bound means nothing, 9e-18 dB absolute). Identical images "
        "are left out: cvref gives inf, cv2 361.2 dB (see cvref.compat.opencv.PSNR)",
    ),
)
