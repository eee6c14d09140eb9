"""The ``cvref`` command line: conform, bench (smoke run on the smallest size), list."""

from __future__ import annotations

import json

import pytest

from cvref.conformance._bench import parse_size
from cvref.conformance._cli import main


def test_conform_writes_both_reports(tmp_path, capsys):
    assert main(["conform", "--ops", "LUT,negative", "--out", str(tmp_path)]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    names = {r["name"] for r in report["results"]}
    assert {"LUT/opencv", "negative/skimage"} <= names
    assert all(r["passed"] for r in report["results"])
    meta = report["meta"]
    for key in ("numpy", "opencv", "skimage", "colour", "opencv_ipp", "cpu", "cpu_flags"):
        assert key in meta
    md = (tmp_path / "report.md").read_text()
    assert "| LUT/opencv | exact | pass |" in md
    assert "entries within their tier" in capsys.readouterr().out


def test_conform_fails_with_a_wrong_candidate(tmp_path, capsys):
    assert (
        main(
            [
                "conform",
                "--ops",
                "LUT,add",
                "--candidate",
                "tests.wrong_cv2",
                "--out",
                str(tmp_path),
            ]
        )
        == 1
    )
    out = capsys.readouterr().out
    assert "LUT/opencv FAIL" in out
    assert "not covered by tests.wrong_cv2" in out


def test_conform_candidate_cv2_is_exact_everywhere(tmp_path):
    assert main(["conform", "--candidate", "cv2", "--out", str(tmp_path)]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    results = report["results"]
    assert results
    assert all(r["oracle"] == "opencv" for r in results)
    assert all(r["status"] == "pass" and r["max_abs"] == 0 for r in results)


def test_unknown_pattern_is_an_error(tmp_path, capsys):
    assert main(["conform", "--ops", "no_such_op", "--out", str(tmp_path)]) == 2
    assert "no entry matches" in capsys.readouterr().err


def test_bench_smoke_on_the_smallest_size(tmp_path):
    code = main(
        [
            "bench",
            "--ops",
            "LUT/opencv,negative/skimage",
            "--sizes",
            "64x48",
            "--repeats",
            "2",
            "--out",
            str(tmp_path),
        ]
    )
    assert code == 0
    data = json.loads((tmp_path / "bench.json").read_text())
    rows = data["results"]
    assert {r["entry"] for r in rows} == {"LUT/opencv", "negative/skimage"}
    for r in rows:
        assert (r["width"], r["height"]) == (64, 48)
        for timing in r["contenders"].values():
            assert timing["median_ms"] > 0
    lut = [r for r in rows if r["entry"] == "LUT/opencv"]
    assert {"cvref", "cv2 1T", "cv2"} <= set(lut[0]["contenders"])
    assert (tmp_path / "bench.md").exists()
    assert (tmp_path / "bench.png").stat().st_size > 1000


def test_list(capsys):
    assert main(["list", "--ops", "gamma_correct"]) == 0
    out = capsys.readouterr().out
    assert "gamma_correct/skimage-uint16" in out
    assert "divergent" in out


def test_parse_size():
    assert parse_size("1920x1080") == (1920, 1080)
    with pytest.raises(ValueError, match="width x height"):
        parse_size("1920")
