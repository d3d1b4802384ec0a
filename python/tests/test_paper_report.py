"""The paper's report from Python (gridnav.write_paper): the report the command line writes, with
its claims as objects; bad options refused before anything runs."""
import csv
import importlib.util
import json
import math
import os

import pytest

import gridnav

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXPERIMENTS = os.path.join(ROOT, "experiments")
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "data")
PINNED = os.path.join(ROOT, "tests", "data", "paper_figures.json")


def paper_figures():
    spec = importlib.util.spec_from_file_location("paper_figures", os.path.join(ROOT, "tests", "cli", "paper_figures.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_write_paper_writes_the_report_and_its_claims(tmp_path):
    out = tmp_path / "paper"
    lines = []
    s = gridnav.write_paper(out=str(out), runs=1, experiments=EXPERIMENTS, data=SHARED, every=100000,
                            suites=False, phases=1, log=lines.append)
    assert isinstance(s, gridnav.PaperSummary)
    assert s.report == str(out / "report.md") and os.path.exists(s.report)
    assert lines[0] == "paper: Table 2 on the simple map (1 runs)"
    assert any("random mover phases" in line for line in lines)
    assert s.wall_s > 0 and s.threads >= 1
    # The claims are claims.csv's rows: one per case (a claim without a case gets one).
    with open(out / "claims.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    flat = [(c, k) for c in s.claims for k in (c.cases or [None])]
    assert len(rows) == len(flat)
    def same(text, value):  # claims.csv writes a number with 6 significant digits, nan as nothing
        return text == "" if math.isnan(value) else float(text) == pytest.approx(value, rel=1e-5)

    for row, (claim, case) in zip(rows, flat):
        assert isinstance(claim, gridnav.Claim)
        assert row["claim"] == claim.quote and row["verdict"] == claim.verdict
        assert row["rule"] == claim.rule and row["measure"] == claim.measure
        if case is not None:
            assert isinstance(case, gridnav.ClaimCase)
            assert row["case"] == case.name and (row["holds"] == "yes") == case.holds
            assert (row["evident"] == "yes") == case.evident
            for column, value in (("measured", case.measured), ("paper", case.paper), ("lo", case.lo),
                                  ("hi", case.hi)):
                assert same(row[column], value), (column, row[column], value)
    with open(s.report) as f:
        report = f.read()
    for claim in s.claims:
        assert claim.quote in report and claim.evidence in report and claim.context in report
    verdicts = {c.quote: c.verdict for c in s.claims}
    assert verdicts["It preserves path quality, with overall shorter paths."] == "confirmed"
    # Parity with the command line: the figures that depend on neither the clock nor --every,
    # --phases or the suites (Table 2 on the paper's maps, the dynamic runs) are those the CLI
    # test pins for its run of `gridnav paper`.
    got = paper_figures().figures(str(out))
    with open(PINNED) as f:
        pinned = json.load(f)["tables"]
    for table in ("table2.csv", "table2_reductions.csv", "dynamic_runs.csv", "encounters.csv"):
        assert got[table] == pinned[table], table
    assert "suites.csv" not in got  # suites=False


def test_write_paper_refuses_bad_options_before_it_runs(tmp_path):
    with pytest.raises(ValueError, match="--runs must be 1..1000"):
        gridnav.write_paper(out=str(tmp_path / "p"), runs=0, experiments=EXPERIMENTS)
    with pytest.raises(ValueError, match="no scenarios/ in it"):
        gridnav.write_paper(out=str(tmp_path / "p"), experiments=str(tmp_path))
    foreign = tmp_path / "home"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="holds no report.md; not replacing it"):
        gridnav.write_paper(out=str(foreign), runs=1, experiments=EXPERIMENTS, data=SHARED, every=100000,
                            suites=False, phases=1)
    assert (foreign / "notes.txt").read_text() == "mine"
    assert not (tmp_path / "p").exists()
