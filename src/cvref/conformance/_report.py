"""The conformance report: ``report.md`` and ``report.json``."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from cvref.conformance._runner import EntryResult

__all__ = ["summary_table", "write_report"]


def _num(v: float) -> str:
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    return f"{v:.3g}"


def summary_table(results: list[EntryResult]) -> list[str]:
    """Markdown table rows: entry, tier, status, cases, max, mean, % differing, worst."""
    rows = [
        "| entry | tier | status | cases | max abs | mean abs | % differ "
        "| worst at (cand, oracle) |",
        "|---|---|---|---:|---:|---:|---:|---|",
    ]
    for r in results:
        worst = f"{list(r.worst)} {r.worst_values}" if r.n_diff else ""
        status = {"pass": "pass", "fail": "**FAIL**", "error": "**ERROR**"}.get(r.status, r.status)
        rows.append(
            f"| {r.name} | {r.tier} | {status} | {r.n_cases} | {_num(r.max_abs)} | "
            f"{_num(r.mean_abs)} | {100 * r.frac_diff:.3g} | {worst} |"
        )
    return rows


def write_report(results: list[EntryResult], out: Path, meta: dict[str, Any]) -> tuple[Path, Path]:
    """Write ``report.json`` and ``report.md`` into `out`; return their paths."""
    out.mkdir(parents=True, exist_ok=True)
    payload = {"meta": meta, "results": [r.as_dict() for r in results]}
    js = out / "report.json"
    js.write_text(json.dumps(payload, indent=2, default=str) + "\n", encoding="utf-8")
    failed = [r for r in results if not r.passed]
    lines = [
        "# cvref conformance report",
        "",
        f"{len(results) - len(failed)} of {len(results)} entries within their tier"
        + (f"; **{len(failed)} failed**." if failed else "."),
        "",
        "## Environment",
        "",
        *(f"- {k}: {v}" for k, v in meta.items()),
        "",
        "## Entries",
        "",
        *summary_table(results),
        "",
    ]
    if failed:
        lines += ["## Failures", ""]
        lines += [f"- **{r.name}** ({r.status}): {r.message}" for r in failed]
        lines.append("")
    reasons = [r for r in results if r.reason]
    if reasons:
        lines += ["## Tiers and divergences explained", ""]
        lines += [f"- **{r.name}** — {r.tier}: {r.reason}" for r in reasons]
        lines.append("")
    md = out / "report.md"
    md.write_text("\n".join(lines), encoding="utf-8")
    return md, js
