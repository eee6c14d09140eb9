"""Benchmarks: candidate against oracle(s), timed side by side in one process.

Method (see the performance notes of the project): every sample starts with at
least `warm_s` of calls to the same contender (OpenCV's kernels run about 2x slower
for their first calls after other work), then times an inner loop of at least
`inner_s`; contenders are interleaved sample by sample; medians and the
inter-quartile range are reported. OpenCV is timed single-threaded
(``cv2.setNumThreads(1)``) and at its default thread count. The peak memory
allocated by one cvref call is measured with tracemalloc.
"""

from __future__ import annotations

import copy
import json
import time
import tracemalloc
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cvref.conformance._registry import Case, Entry, bound, resolve
from cvref.conformance.strategies import make_image

__all__ = ["SIZES", "BenchRow", "bench_entry", "parse_size", "write_bench"]

#: (width, height) of the default sizes.
SIZES: tuple[tuple[int, int], ...] = ((512, 512), (1920, 1080), (3840, 2160))


def parse_size(text: str) -> tuple[int, int]:
    """``"1920x1080"`` -> (1920, 1080) as (width, height)."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise ValueError(f"size must look like 1920x1080 (width x height), got {text!r}") from None
    if w < 1 or h < 1:
        raise ValueError(f"size must be positive, got {text!r}")
    return w, h


@dataclass
class BenchRow:
    """Timings of one entry at one size, dtype and channel count (milliseconds)."""

    entry: str
    op: str
    oracle: str
    width: int
    height: int
    dtype: str
    channels: int
    contenders: dict[str, dict[str, float]] = field(default_factory=dict)
    peak_mib: float = 0.0

    @property
    def pixels(self) -> int:
        return self.width * self.height

    def ratio(self, other: str) -> float:
        """Median time of cvref divided by that of `other`."""
        return self.contenders["cvref"]["median_ms"] / self.contenders[other]["median_ms"]


def _sample(fn: Callable[[], Any], warm_s: float, inner_s: float) -> float:
    """Warm for `warm_s`, then the mean time per call over >= `inner_s` (seconds)."""
    end = time.perf_counter() + warm_s
    while time.perf_counter() < end:
        fn()
    n, start = 0, time.perf_counter()
    while True:
        fn()
        n += 1
        elapsed = time.perf_counter() - start
        if elapsed >= inner_s:
            return elapsed / n


def _bound(fn: Callable[..., Any], case: Case) -> Callable[[], Any]:
    args, kwargs = copy.deepcopy(case.args), copy.deepcopy(case.kwargs)
    return lambda: fn(*args, **kwargs)


def _peak_mib(call: Callable[[], Any]) -> float:
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        call()
        return tracemalloc.get_traced_memory()[1] / 2**20
    finally:
        tracemalloc.stop()


def bench_entry(
    entry: Entry,
    sizes: tuple[tuple[int, int], ...] = SIZES,
    *,
    repeats: int = 7,
    warm_s: float = 0.05,
    inner_s: float = 0.02,
) -> list[BenchRow]:
    """Time one entry (candidate vs oracle) at every size, dtype and channel count."""
    if entry.bench is None:
        return []
    candidate = bound(entry, resolve(entry.candidate))
    oracle = bound(entry, resolve(entry.bench.reference or entry.reference))
    cv2 = None
    if entry.oracle == "opencv":
        import cv2
    rows = []
    for width, height in sizes:
        for dtype in entry.bench.dtypes:
            for channels in entry.bench.channels:
                shape = (height, width) if channels == 1 else (height, width, channels)
                case = entry.bench.make(make_image(shape, dtype, "uniform", seed=1))
                contenders: dict[str, Callable[[], Any]] = {"cvref": _bound(candidate, case)}
                if cv2 is not None:
                    contenders["cv2 1T"] = _bound(oracle, case)
                    contenders["cv2"] = _bound(oracle, case)
                else:
                    contenders[entry.oracle] = _bound(oracle, case)
                samples: dict[str, list[float]] = {k: [] for k in contenders}
                default_threads = cv2.getNumThreads() if cv2 is not None else 0
                try:
                    for _ in range(repeats):
                        for label, call in contenders.items():
                            if cv2 is not None:
                                cv2.setNumThreads(1 if label == "cv2 1T" else default_threads)
                            samples[label].append(_sample(call, warm_s, inner_s) * 1e3)
                finally:
                    if cv2 is not None:
                        cv2.setNumThreads(default_threads)
                row = BenchRow(entry.name, entry.op, entry.oracle, width, height, dtype, channels)
                for label, ms in samples.items():
                    q1, med, q3 = np.percentile(ms, [25, 50, 75])
                    row.contenders[label] = {"median_ms": float(med), "iqr_ms": float(q3 - q1)}
                row.peak_mib = _peak_mib(contenders["cvref"])
                rows.append(row)
    return rows


def write_bench(rows: list[BenchRow], out: Path, meta: dict[str, Any]) -> list[Path]:
    """Write ``bench.json``, ``bench.md`` and (with matplotlib) ``bench.png``."""
    out.mkdir(parents=True, exist_ok=True)
    js = out / "bench.json"
    js.write_text(
        json.dumps({"meta": meta, "results": [asdict(r) for r in rows]}, indent=2) + "\n",
        encoding="utf-8",
    )
    lines = [
        "# cvref benchmark",
        "",
        "Median time per call in ms (± inter-quartile range), contenders interleaved in one",
        "process, each sample warmed first. `ratio` = cvref / oracle: below 1 cvref is faster.",
        "`cv2 1T` is OpenCV with `cv2.setNumThreads(1)`, `cv2` at its default thread count.",
        "",
        *(f"- {k}: {v}" for k, v in meta.items()),
        "",
        "| entry | size | dtype | C | cvref | oracle | oracle ms | ratio | cv2 (default) ms "
        "| peak MiB |",
        "|---|---|---|---:|---:|---|---:|---:|---:|---:|",
    ]
    for r in rows:
        c = r.contenders
        main = "cv2 1T" if "cv2 1T" in c else r.oracle
        extra = f"{c['cv2']['median_ms']:.3f}" if "cv2" in c else ""
        lines.append(
            f"| {r.entry} | {r.width}x{r.height} | {r.dtype} | {r.channels} | "
            f"{c['cvref']['median_ms']:.3f} ± {c['cvref']['iqr_ms']:.3f} | {main} | "
            f"{c[main]['median_ms']:.3f} ± {c[main]['iqr_ms']:.3f} | {r.ratio(main):.2f} | "
            f"{extra} | {r.peak_mib:.1f} |"
        )
    md = out / "bench.md"
    md.write_text("\n".join(lines) + "\n", encoding="utf-8")
    paths = [md, js]
    png = _plot(rows, out / "bench.png")
    if png is not None:
        paths.append(png)
    return paths


def _plot(rows: list[BenchRow], path: Path) -> Path | None:
    try:
        import matplotlib

        if not hasattr(matplotlib, "__version__"):  # a stand-in some packages register
            raise ImportError("matplotlib")
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        print("matplotlib is not installed: no plot (pip install 'cvref[bench]')")
        return None
    groups: dict[str, list[BenchRow]] = {}
    for r in rows:
        groups.setdefault(r.entry, []).append(r)
    n = len(groups)
    cols = min(3, n) or 1
    nrows = -(-n // cols) or 1
    fig, axes = plt.subplots(nrows, cols, figsize=(5 * cols, 3.6 * nrows), squeeze=False)
    for ax, (name, group) in zip(axes.flat, groups.items(), strict=False):
        series: dict[str, list[tuple[int, float]]] = {}
        for r in group:
            for label, t in r.contenders.items():
                series.setdefault(f"{label} {r.dtype} C{r.channels}", []).append(
                    (r.pixels, t["median_ms"])
                )
        for label, pts in sorted(series.items()):
            pts.sort()
            style = "-" if label.startswith("cvref") else "--"
            ax.loglog([p for p, _ in pts], [t for _, t in pts], style, marker="o", label=label)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_title(name)
        ax.set_xlabel("pixels")
        ax.set_ylabel("ms per call")
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
