"""``skimage.transform`` estimation and ``skimage.measure.ransac`` (scikit-image 0.26).

The transform classes of :mod:`cvref.compat._skimage_geometry` gain scikit-image's
estimation API: ``Cls.from_estimate(src, dst[, weights])`` returns an instance, or a
falsy :class:`FailedEstimation` whose ``str()`` is the reason; the deprecated
``tf.estimate(src, dst)`` returns a bool (FutureWarning); ``tf.residuals(src, dst)``.

- ``ProjectiveTransform`` / ``AffineTransform``: total least squares. Each point set
  is centred and divided by the RMS of its centred coordinates (over all 2N values);
  the 2N rows (all x-equations, then all y-equations; each scaled by
  ``sqrt(w_i / max(w))`` with weights) are solved by the right singular vector of the
  smallest singular value, divided by its last element, de-normalised and divided by
  H[2, 2]. No rank test: collinear input "succeeds" with a meaningless matrix, as in
  scikit-image.
- ``EuclideanTransform`` / ``SimilarityTransform``: Umeyama's closed form with
  scikit-image's rank handling (rank 0 fails with "Poor conditioning for estimation").
- ``ransac``: ``numpy.random.default_rng(rng)``, samples ``rng.choice(N, m,
  replace=False)`` drawn one ahead, inliers ``residual < threshold`` (strict), ties
  broken by the smaller sum of squared residuals, scikit-image's dynamic trial count;
  the final model is estimated on the best inliers, which are not re-classified.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import ShapeError
from cvref.compat import _skimage_geometry as _geo

__all__ = [
    "AffineTransform",
    "EuclideanTransform",
    "FailedEstimation",
    "FailedEstimationAccessError",
    "ProjectiveTransform",
    "SimilarityTransform",
    "estimate_transform",
    "ransac",
]


class FailedEstimationAccessError(AttributeError):
    """An attribute of a failed estimation was read."""


class FailedEstimation:
    """The falsy result of a failed ``from_estimate``; ``str()`` gives the reason.

    Parameters
    ----------
    message : str
        Why the estimation failed.
    """

    def __init__(self, message: str) -> None:
        object.__setattr__(self, "message", message)

    def __bool__(self) -> bool:
        return False

    def __str__(self) -> str:
        return self.message

    def __repr__(self) -> str:
        return f"FailedEstimation({self.message!r})"

    def __getattr__(self, name: str) -> Any:
        raise FailedEstimationAccessError(
            f"{name!r} of a failed estimation: {self.message} (test the result with "
            "`if not tf:` before using it)"
        )


def _coords(value: ArrayLike, name: str) -> NDArray[np.float64]:
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ShapeError(f"{name} must be (N, 2) as (x, y), got shape {np.shape(value)}")
    return arr


def _center_and_normalize(points: NDArray[np.float64]) -> tuple[NDArray, NDArray] | None:
    """(T, T(points)) with the RMS of the centred coordinates scaled to 1; None if 0."""
    c = points.mean(axis=0)
    centred = points - c
    rms = math.sqrt(float(np.mean(centred * centred)))
    if rms == 0:
        return None
    t = np.array([[1 / rms, 0.0, -c[0] / rms], [0.0, 1 / rms, -c[1] / rms], [0.0, 0.0, 1.0]])
    return t, centred / rms


def _tls(
    src: NDArray, dst: NDArray, weights: ArrayLike | None, affine: bool, name: str
) -> NDArray[np.float64] | str:
    """scikit-image's projective/affine total least squares; a message on failure."""
    ns, nd = _center_and_normalize(src), _center_and_normalize(dst)
    if ns is None or nd is None:
        return f"{name}: Scaling generated NaN values"
    (ts, s), (td, d) = ns, nd
    n = src.shape[0]
    x, y = s[:, 0], s[:, 1]
    u, v = d[:, 0], d[:, 1]
    a = np.zeros((2 * n, 9))
    a[:n, 0], a[:n, 1], a[:n, 2] = x, y, 1.0
    a[n:, 3], a[n:, 4], a[n:, 5] = x, y, 1.0
    a[:n, 6], a[:n, 7], a[:n, 8] = -x * u, -y * u, -u
    a[n:, 6], a[n:, 7], a[n:, 8] = -x * v, -y * v, -v
    if affine:
        a = a[:, [0, 1, 2, 3, 4, 5, 8]]
    if weights is not None:
        w = np.asarray(weights, dtype=np.float64).reshape(-1)
        if w.shape != (n,):
            raise ShapeError(f"weights must have shape ({n},), got {np.shape(weights)}")
        sw = np.sqrt(w / w.max())
        a = a * np.concatenate([sw, sw])[:, None]
    vt = np.linalg.svd(a, full_matrices=a.shape[0] < a.shape[1])[2]
    h = vt[-1]
    if np.isclose(h[-1], 0):
        return f"{name}: Right singular vector has 0 final element"
    h = h / h[-1]
    if affine:
        m = np.array([[h[0], h[1], h[2]], [h[3], h[4], h[5]], [0.0, 0.0, 1.0]])
    else:
        m = h.reshape(3, 3)
    m = np.linalg.inv(td) @ m @ ts
    return m / m[2, 2]


def _umeyama(src: NDArray, dst: NDArray, with_scale: bool, name: str) -> NDArray[np.float64] | str:
    """scikit-image's Umeyama estimate (rank 0: failure)."""
    num, dim = src.shape
    ms, md = src.mean(axis=0), dst.mean(axis=0)
    sd, dd = src - ms, dst - md
    a = dd.T @ sd / num
    d = np.ones(dim)
    if np.linalg.det(a) < 0:
        d[dim - 1] = -1
    t = np.eye(dim + 1)
    u, s, vt = np.linalg.svd(a)
    tol = s.max() * max(a.shape) * np.finfo(float).eps if s.size else 0.0
    rank = int(np.count_nonzero(s > tol))
    if rank == 0:
        return f"{name}: Poor conditioning for estimation"
    if rank == dim - 1:
        if np.linalg.det(u) * np.linalg.det(vt) > 0:
            t[:dim, :dim] = u @ vt
        else:
            keep = d[dim - 1]
            d[dim - 1] = -1
            t[:dim, :dim] = u @ np.diag(d) @ vt
            d[dim - 1] = keep
    else:
        t[:dim, :dim] = u @ np.diag(d) @ vt
    scale = 1.0 / sd.var(axis=0).sum() * (s @ d) if with_scale else 1.0
    t[:dim, dim] = md - scale * (t[:dim, :dim] @ ms)
    t[:dim, :dim] *= scale
    return t


class _Estimating:
    """Mixin: ``from_estimate``, ``estimate`` (deprecated) and ``residuals``."""

    params: NDArray[np.float64]
    _estimator: Callable[..., NDArray[np.float64] | str]

    @classmethod
    def _run(cls, src: ArrayLike, dst: ArrayLike, weights: ArrayLike | None) -> NDArray | str:
        s, d = _coords(src, "src"), _coords(dst, "dst")
        if s.shape != d.shape:
            raise ShapeError(f"src and dst must have the same shape, got {s.shape} and {d.shape}")
        return cls._estimate_matrix(s, d, weights)

    @classmethod
    def _estimate_matrix(cls, s: NDArray, d: NDArray, weights: ArrayLike | None) -> NDArray | str:
        raise NotImplementedError

    @classmethod
    def from_estimate(cls, src: ArrayLike, dst: ArrayLike, weights: ArrayLike | None = None) -> Any:
        """The transform estimated from (N, 2) `src` -> `dst`, or a falsy FailedEstimation."""
        m = cls._run(src, dst, weights)
        if isinstance(m, str):
            return FailedEstimation(m)
        out = cls.__new__(cls)
        out.params = m
        return out

    def estimate(self, src: ArrayLike, dst: ArrayLike, weights: ArrayLike | None = None) -> bool:
        """Deprecated in scikit-image 0.26: estimate in place; False leaves NaN params."""
        warnings.warn(
            "`estimate` is deprecated since version 0.26 and will be removed in version 2.2. "
            f"Please use `{type(self).__name__}.from_estimate` class constructor instead.",
            FutureWarning,
            stacklevel=2,
        )
        m = self._run(src, dst, weights)
        if isinstance(m, str):
            self.params = np.full((3, 3), np.nan)
            return False
        self.params = m
        return True

    def residuals(self, src: ArrayLike, dst: ArrayLike) -> NDArray[np.float64]:
        """Euclidean distances between ``self(src)`` and `dst`, shape (N,)."""
        d = self(src) - np.asarray(dst, dtype=np.float64)  # type: ignore[operator]
        return np.sqrt(np.sum(d * d, axis=1))


class ProjectiveTransform(_Estimating, _geo.ProjectiveTransform):
    """``skimage.transform.ProjectiveTransform`` with its total-least-squares estimation."""

    @classmethod
    def _estimate_matrix(cls, s: NDArray, d: NDArray, weights: ArrayLike | None) -> NDArray | str:
        return _tls(s, d, weights, False, cls.__name__)


class AffineTransform(_Estimating, _geo.AffineTransform):
    """``skimage.transform.AffineTransform`` with its total-least-squares estimation."""

    @classmethod
    def _estimate_matrix(cls, s: NDArray, d: NDArray, weights: ArrayLike | None) -> NDArray | str:
        return _tls(s, d, weights, True, cls.__name__)


class EuclideanTransform(_Estimating, _geo.EuclideanTransform):
    """``skimage.transform.EuclideanTransform`` with Umeyama estimation (no scale)."""

    @classmethod
    def from_estimate(cls, src: ArrayLike, dst: ArrayLike) -> Any:  # type: ignore[override]
        """The transform estimated from (N, 2) `src` -> `dst`, or a falsy FailedEstimation."""
        return super().from_estimate(src, dst)

    @classmethod
    def _estimate_matrix(cls, s: NDArray, d: NDArray, weights: ArrayLike | None) -> NDArray | str:
        return _umeyama(s, d, cls._scaled, cls.__name__)


class SimilarityTransform(EuclideanTransform, _geo.SimilarityTransform):
    """``skimage.transform.SimilarityTransform`` with Umeyama estimation."""


_TTYPES = {
    "euclidean": EuclideanTransform,
    "similarity": SimilarityTransform,
    "affine": AffineTransform,
    "projective": ProjectiveTransform,
}


def estimate_transform(
    ttype: str, src: ArrayLike, dst: ArrayLike, *args: Any, **kwargs: Any
) -> Any:
    """``skimage.transform.estimate_transform``: ``TTYPES[ttype].from_estimate(src, dst, ...)``.

    Parameters
    ----------
    ttype : {"euclidean", "similarity", "affine", "projective"}
        (scikit-image's "piecewise-affine", "fundamental", "essential" and "polynomial"
        are not emulated.)
    src, dst : (N, 2) array_like
        Corresponding points (x, y).

    Returns
    -------
    transform instance or FailedEstimation

    Examples
    --------
    >>> s = np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]])
    >>> np.round(estimate_transform("affine", s, 2 * s + 1).params, 9).tolist()
    [[2.0, 0.0, 1.0], [0.0, 2.0, 1.0], [0.0, 0.0, 1.0]]
    """
    key = ttype.lower() if isinstance(ttype, str) else ttype
    if key not in _TTYPES:
        raise ValueError(f"the transformation type {ttype!r} is not implemented")
    return _TTYPES[key].from_estimate(src, dst, *args, **kwargs)


def _dynamic_max_trials(n_inliers: int, n_samples: int, min_samples: int, probability: float):
    eps = np.spacing(1)
    if probability == 0:
        return 0
    ratio = n_inliers / n_samples
    nom = np.clip(1 - probability, eps, 1 - eps)
    denom = np.clip(1 - ratio**min_samples, eps, 1 - eps)
    return np.ceil(np.log(nom) / np.log(denom))


def ransac(
    data: Any,
    model_class: Any,
    min_samples: int | float,
    residual_threshold: float,
    is_data_valid: Callable[..., bool] | None = None,
    is_model_valid: Callable[..., bool] | None = None,
    max_trials: int = 100,
    stop_sample_num: float = np.inf,
    stop_residuals_sum: float = 0,
    stop_probability: float = 1,
    rng: Any = None,
    initial_inliers: ArrayLike | None = None,
) -> tuple[Any, NDArray[np.bool_] | None]:
    """``skimage.measure.ransac``: (model, inliers) with scikit-image's sampling.

    Parameters
    ----------
    data : ndarray or tuple of ndarray
        E.g. ``(src, dst)``; every array has N rows.
    model_class : class
        With ``from_estimate(*data)`` and ``residuals(*data)`` (the classes here).
    min_samples : int or float
        Sample size (a float in (0, 1) is a fraction of N).
    residual_threshold : float
        Inlier when ``residual < residual_threshold``.
    is_data_valid, is_model_valid : callable, optional
    max_trials, stop_sample_num, stop_residuals_sum, stop_probability
        As scikit-image.
    rng : int, Generator or None
        ``numpy.random.default_rng(rng)``; the same seed gives the same inliers as
        scikit-image.
    initial_inliers : (N,) bool array_like, optional
        Used as the first sample.

    Returns
    -------
    (model, inliers)
        inliers: (N,) bool; ``(None, None)`` with a warning when nothing fits.

    Examples
    --------
    >>> src = np.random.default_rng(0).uniform(0, 100, (30, 2))
    >>> dst = src + 5
    >>> dst[0] += 50
    >>> model, inl = ransac((src, dst), AffineTransform, 3, 1.0, rng=0)
    >>> np.round(model.params, 9).tolist(), bool(inl[0]), int(inl.sum())
    ([[1.0, 0.0, 5.0], [0.0, 1.0, 5.0], [0.0, 0.0, 1.0]], False, 29)
    """
    best_inlier_num = 0
    best_inlier_residuals_sum = np.inf
    best_inliers: NDArray | None = None
    validate_model = is_model_valid is not None
    validate_data = is_data_valid is not None
    gen = np.random.default_rng(rng)
    if not isinstance(data, (tuple, list)):
        data = (data,)
    num_samples = len(data[0])
    if not 0 < min_samples <= num_samples:
        raise ValueError(f"`min_samples` must be in range (0, {num_samples}]")
    if isinstance(min_samples, float) and min_samples < 1:
        min_samples = math.ceil(min_samples * num_samples)
    min_samples = int(min_samples)
    if residual_threshold < 0:
        raise ValueError("`residual_threshold` must be greater than zero")
    if max_trials < 0:
        raise ValueError("`max_trials` must be greater than zero")
    if not 0 <= stop_probability <= 1:
        raise ValueError("`stop_probability` must be in range [0, 1]")
    if initial_inliers is not None and len(initial_inliers) != num_samples:
        raise ValueError(
            f"RANSAC received a vector of initial inliers (length {len(initial_inliers)}) that "
            f"didn't match the number of samples ({num_samples}). The vector of initial inliers "
            "should have the same length as the number of samples and contain only True "
            "(this sample is an initial inlier) and False (this one isn't) values."
        )
    spl_idxs = (
        np.asarray(initial_inliers)
        if initial_inliers is not None
        else gen.choice(num_samples, min_samples, replace=False)
    )
    num_trials = 0
    while num_trials < max_trials:
        num_trials += 1
        samples = [d[spl_idxs] for d in data]
        spl_idxs = gen.choice(num_samples, min_samples, replace=False)
        if validate_data and not is_data_valid(*samples):
            continue
        model = model_class.from_estimate(*samples)
        if not model:
            continue
        if validate_model and not is_model_valid(model, *samples):
            continue
        residuals = np.abs(model.residuals(*data))
        inliers = residuals < residual_threshold
        residuals_sum = residuals.dot(residuals)
        inliers_count = int(np.count_nonzero(inliers))
        if inliers_count > best_inlier_num or (
            inliers_count == best_inlier_num and residuals_sum < best_inlier_residuals_sum
        ):
            best_inlier_num = inliers_count
            best_inlier_residuals_sum = residuals_sum
            best_inliers = inliers
            max_trials = min(
                max_trials,
                _dynamic_max_trials(best_inlier_num, num_samples, min_samples, stop_probability),
            )
            if (
                best_inlier_num >= stop_sample_num
                or best_inlier_residuals_sum <= stop_residuals_sum
            ):
                break
    if best_inliers is not None and np.any(best_inliers):
        data_inliers = [d[best_inliers] for d in data]
        model = model_class.from_estimate(*data_inliers)
        if validate_model and model and not is_model_valid(model, *data_inliers):
            warnings.warn("Estimated model is not valid. Try increasing max_trials.", stacklevel=2)
        return model, best_inliers
    warnings.warn("No inliers found. Model not fitted", stacklevel=2)
    return None, None
