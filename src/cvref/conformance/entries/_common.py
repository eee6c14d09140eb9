"""Case strategies and entry factories shared by the entry modules."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from hypothesis import strategies as st

from cvref.conformance._registry import Case, Entry
from cvref.conformance.strategies import images

__all__ = ["CV", "SK", "cases_of", "image_cases", "one_image", "opencv_entry"]

CV = "cvref.compat.opencv."
SK = "cvref.compat.skimage."


def image_cases(
    *,
    dtypes: Sequence[str] = ("uint8", "uint16", "float32", "float64"),
    channels: Sequence[int] = (1, 3, 4),
    overrange: bool = False,
    nonfinite: bool = False,
    views: bool = True,
    **params: st.SearchStrategy[Any],
) -> Callable[[], st.SearchStrategy[Case]]:
    """``cases()`` for ``f(image, **params)`` with each param drawn from its strategy."""

    def cases() -> st.SearchStrategy[Case]:
        img = images(
            dtypes=dtypes, channels=channels, overrange=overrange, nonfinite=nonfinite, views=views
        )
        return st.fixed_dictionaries(params).flatmap(
            lambda kw: img.map(lambda i: Case((i,), dict(kw)))
        )

    return cases


def cases_of(build: Callable[[], st.SearchStrategy[Case]]) -> Callable[[], st.SearchStrategy[Case]]:
    """Identity, for symmetry where a module builds its own strategy."""
    return build


def one_image(image: Any) -> Case:
    """Bench maker: the generated image as the only argument."""
    return Case((image,))


def opencv_entry(name: str, cases: Any, **kw: Any) -> Entry:
    """``cvref.compat.opencv.<name>`` against ``cv2.<name>``; `compat` defaults to `name`."""
    kw.setdefault("compat", name)
    return Entry(name, "opencv", CV + name, "cv2." + name, cases, **kw)
