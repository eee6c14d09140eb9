"""What a report records about the machine and the oracles."""

from __future__ import annotations

import importlib
import os
import platform
import sys
from typing import Any

import numpy as np

from cvref.conformance._registry import ORACLES

__all__ = ["environment"]


def _cpu() -> tuple[str, list[str]]:
    model, flags = platform.processor() or platform.machine(), []
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name") and model in ("", platform.machine()):
                    model = line.split(":", 1)[1].strip()
                elif line.startswith("flags") and not flags:
                    flags = line.split(":", 1)[1].split()
    except OSError:
        pass
    wanted = (
        "sse4_2",
        "avx",
        "avx2",
        "fma",
        "avx512f",
        "avx512bw",
        "avx512vl",
        "avx512_vnni",
        "neon",
    )
    return model, [f for f in flags if f in wanted]


def environment() -> dict[str, Any]:
    """Versions of Python, NumPy and each oracle, OpenCV's IPP state and threads, the CPU."""
    model, flags = _cpu()
    env: dict[str, Any] = {
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "cpu": model,
        "cpu_flags": flags,
        "cpu_count": os.cpu_count(),
        "numpy": np.__version__,
    }
    import cvref

    env["cvref"] = cvref.__version__
    for name, (module, dist) in ORACLES.items():
        try:
            mod = importlib.import_module(module)
        except ImportError:
            env[name] = f"not installed ({dist})"
            continue
        env[name] = getattr(mod, "__version__", "?")
        if module == "cv2":
            env["opencv_ipp"] = bool(mod.ipp.useIPP())
            env["opencv_ipp_version"] = mod.ipp.getIppVersion()
            env["opencv_threads"] = mod.getNumThreads()
            env["opencv_simd"] = _cv2_simd(mod)
    return env


def _cv2_simd(cv2: Any) -> str:
    try:
        info = cv2.getBuildInformation()
    except Exception:  # pragma: no cover - depends on the build
        return "?"
    for line in info.splitlines():
        if "Dispatched code generation" in line:
            return line.split(":", 1)[1].strip()
    return "?"
