"""The ``cvref`` command: ``cvref conform``, ``cvref bench``, ``cvref list``."""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from pathlib import Path

__all__ = ["main"]

_INTERFACES = {"opencv": "cvref.compat.opencv", "skimage": "cvref.compat.skimage"}


def _progress(i: int, n: int, text: str) -> None:
    width = 24
    done = int(width * i / n) if n else width
    bar = "#" * done + "-" * (width - done)
    end = "\n" if i == n or not sys.stderr.isatty() else "\r"
    sys.stderr.write(f"[{bar}] {i}/{n} {text:<50.50}{end}")
    sys.stderr.flush()


def _conform(ns: argparse.Namespace) -> int:
    from cvref.conformance._environment import environment
    from cvref.conformance._registry import registered
    from cvref.conformance._report import summary_table, write_report
    from cvref.conformance._runner import EntryResult, check_entry

    selected = registered(ns.ops)
    if not selected:
        print(f"no entry matches {ns.ops!r}; see 'cvref list'", file=sys.stderr)
        return 2
    substitute = None
    if ns.candidate:
        try:
            substitute = importlib.import_module(ns.candidate)
        except ImportError as exc:
            print(f"cannot import --candidate {ns.candidate}: {exc}", file=sys.stderr)
            return 2
        compat_prefix = _INTERFACES[ns.interface]
        selected = [
            e
            for e in selected
            if e.compat
            and isinstance(e.candidate, str)
            and e.candidate.startswith(compat_prefix + ".")
        ]
    results: list[EntryResult] = []
    for i, entry in enumerate(selected, 1):
        _progress(i - 1, len(selected), entry.name)
        if substitute is not None:
            fn = getattr(substitute, entry.compat or "", None)
            if fn is None:
                r = EntryResult(entry.name, entry.op, entry.oracle, str(entry.tier), entry.reason)
                r.passed, r.status = True, "not covered"
                r.message = f"{ns.candidate} has no {entry.compat}"
                results.append(r)
                continue
            results.append(check_entry(entry, profile=ns.profile, candidate=fn))
        else:
            results.append(check_entry(entry, profile=ns.profile))
    _progress(len(selected), len(selected), "done")
    meta = environment()
    meta["profile"] = ns.profile
    meta["candidate"] = ns.candidate or "cvref"
    md, js = write_report(results, Path(ns.out), meta)
    print("\n".join(summary_table(results)))
    covered = [r for r in results if r.status != "not covered"]
    failed = [r for r in covered if not r.passed]
    for r in failed:
        print(f"\n{r.name} {r.status.upper()}: {r.message}")
    missing = [r.name for r in results if r.status == "not covered"]
    if missing:
        print(f"\nnot covered by {ns.candidate}: {', '.join(missing)}")
    print(
        f"\n{len(covered) - len(failed)}/{len(covered)} entries within their tier; "
        f"wrote {md} and {js}"
    )
    return 1 if failed else 0


def _bench(ns: argparse.Namespace) -> int:
    from cvref.conformance._bench import SIZES, bench_entry, parse_size, write_bench
    from cvref.conformance._environment import environment
    from cvref.conformance._registry import registered

    sizes = tuple(parse_size(s) for s in ns.sizes) if ns.sizes else SIZES
    selected = [e for e in registered(ns.ops) if e.bench is not None]
    if not selected:
        print(f"no benchmarked entry matches {ns.ops!r}; see 'cvref list'", file=sys.stderr)
        return 2
    rows = []
    for i, entry in enumerate(selected, 1):
        _progress(i - 1, len(selected), entry.name)
        rows += bench_entry(entry, sizes, repeats=ns.repeats)
    _progress(len(selected), len(selected), "done")
    paths = write_bench(rows, Path(ns.out), environment())
    print(paths[0].read_text(encoding="utf-8"))
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0


def _list(ns: argparse.Namespace) -> int:
    from cvref.conformance._registry import registered

    for e in registered(ns.ops):
        bench = " [bench]" if e.bench else ""
        print(f"{e.name:<36} {e.tier!s:<28}{bench}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``cvref`` command."""
    parser = argparse.ArgumentParser(prog="cvref", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("conform", help="run the conformance registry and write report.md/json")
    p.add_argument("--ops", action="append", help="glob over entry names (repeatable, commas ok)")
    p.add_argument("--profile", choices=("ci", "thorough"), default="ci")
    p.add_argument("--out", default="conformance-report", help="output folder")
    p.add_argument("--candidate", help="module replacing cvref's compat functions (e.g. cv2)")
    p.add_argument(
        "--interface",
        choices=sorted(_INTERFACES),
        default="opencv",
        help="which compat profile --candidate claims (default opencv)",
    )
    p.set_defaults(func=_conform)

    b = sub.add_parser("bench", help="time cvref against the oracles; write bench.md/json/png")
    b.add_argument("--ops", action="append", help="glob over entry names")
    b.add_argument(
        "--sizes", nargs="+", help="WIDTHxHEIGHT ... (default 512x512 1920x1080 3840x2160)"
    )
    b.add_argument("--repeats", type=int, default=7, help="samples per contender")
    b.add_argument("--out", default="bench-report", help="output folder")
    b.set_defaults(func=_bench)

    ls = sub.add_parser("list", help="list the registry entries")
    ls.add_argument("--ops", action="append")
    ls.set_defaults(func=_list)

    ns = parser.parse_args(argv)
    return int(ns.func(ns))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
