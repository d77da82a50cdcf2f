"""The typed results layer: summary.json and study.json read and written by one piece of
code each, their published JSON Schemas, and the format version.

The files come from the load-case study's reduced version (two short cases through both
FMUs, a few seconds; marked needs_tunnel); the schema and version tests need no FMU.
"""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from sft_harness import ROOT, report, result_types, study
from sft_harness.result_types import FORMAT_VERSION, FormatError

needs_tunnel = pytest.mark.needs_tunnel
SCHEMA_DIR = ROOT / "docs" / "schema"


@pytest.fixture(scope="module")
def reduced_lc(tmp_path_factory):
    """The reduced load-case study, run once."""
    from sft_harness import DIST
    if not (DIST / "SftTunnel.fmu").exists():
        pytest.fail(f"{DIST / 'SftTunnel.fmu'} does not exist: build it with `make fmus`", pytrace=False)
    out = tmp_path_factory.mktemp("lc_reduced")
    st = study.reduced(study.load_study("load_cases"))
    res = study.run_study(st, out, jobs=2, progress=False, log=lambda m: None)
    assert not res.failed, res.failed
    return out


def _files(out: Path) -> list[Path]:
    return sorted(out.glob("cases/*/summary.json")) + [out / "study.json"]


def _validator(kind: str) -> jsonschema.Draft202012Validator:
    schema = json.loads((SCHEMA_DIR / f"{kind}.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@needs_tunnel
def test_real_files_carry_the_format_version_and_round_trip_byte_for_byte(reduced_lc):
    """Read typed and written again, every summary.json and study.json is the same file."""
    for path in _files(reduced_lc):
        text = path.read_text()
        assert json.loads(text)["format_version"] == FORMAT_VERSION, path
        if path.name == "summary.json":
            typed = result_types.read_summary(path)
            assert isinstance(typed.run, result_types.RunInfo) and typed.run.status == "ok"
            assert result_types.summary_text(typed) == text, path
        else:
            typed = result_types.read_study(path)
            assert sorted(c.label for c in typed.cases) == ["lc8-v100", "still-v100"]
            assert all(c.figures.midspan.w_z.steady_half_range > 0 for c in typed.cases)
            assert result_types.study_text(typed) == text, path


@needs_tunnel
def test_the_json_written_is_the_former_json_plus_the_version(reduced_lc):
    """The files are the dicts as they were written before (json.dumps, indent 2), byte for
    byte, with one more key at the end: format_version."""
    for path in _files(reduced_lc):
        text = path.read_text()
        data = json.loads(text)
        assert list(data)[-1] == "format_version"
        data.pop("format_version")
        former = json.dumps(data, indent=2, allow_nan=False) + "\n"
        assert text == former[:-3] + f',\n  "format_version": "{FORMAT_VERSION}"\n}}\n', path


@needs_tunnel
def test_real_files_validate_against_the_published_schemas(reduced_lc):
    for path in _files(reduced_lc):
        v = _validator("summary" if path.name == "summary.json" else "study")
        errors = [f"{e.json_path}: {e.message}" for e in v.iter_errors(json.loads(path.read_text()))]
        assert not errors, (path, errors[:5])
    # and the schema is not a pass-everything: a wrong type is caught
    bad = json.loads((sorted(reduced_lc.glob("cases/*/summary.json"))[0]).read_text())
    bad["run"]["steps"] = "many"
    del bad["checks"]
    msgs = [e.message for e in _validator("summary").iter_errors(bad)]
    assert any("'checks' is a required property" in m for m in msgs), msgs
    assert any("'many' is not of type 'integer'" in m for m in msgs), msgs


def _extra_keys(value, where: str) -> list[str]:
    """Every key a typed object read from a file holds as a newer minor version's (extra)."""
    if isinstance(value, result_types.Record):
        out = [f"{where}.{k}" for k in value.extra]
        for f in result_types._fields(value):
            out += _extra_keys(getattr(value, f.name), f"{where}.{f.name}")
        return out
    if isinstance(value, dict):
        return [x for k, v in value.items() for x in _extra_keys(v, f"{where}.{k}")]
    if isinstance(value, list):
        return [x for i, v in enumerate(value) for x in _extra_keys(v, f"{where}[{i}]")]
    return []


@needs_tunnel
def test_the_comfort_sub_report_is_typed_to_its_last_key(reduced_lc):
    """A car's comfort in summary.json reads as CarComfort: the Sperling indices, both MSDVs
    and EN 12299 as attributes; no key of a real file is left over as unknown; the schema
    checks the types inside it."""
    for path in sorted(reduced_lc.glob("cases/*/summary.json")):
        typed = result_types.read_summary(path)
        assert not _extra_keys(typed, "summary"), (path, _extra_keys(typed, "summary")[:5])
        car = typed.cars["T1.car1"].comfort
        assert isinstance(car, result_types.CarComfort) and car.skipped is None
        rep = car.report
        assert rep.sperling["az_centre"]["quality"].line_sum == car.sperling_line_sum["az_centre"]["quality"]
        assert rep.sperling["ay_centre"]["comfort_lateral"].channel == "ay_centre"
        assert rep.en12299.n_mv > 0 and rep.msdv_iso.msdv > 0 and rep.msdv_thesis.ir_feeling
        assert rep.window_end_s - rep.window_start_s == pytest.approx(rep.duration_s)
    bad = json.loads((sorted(reduced_lc.glob("cases/*/summary.json"))[0]).read_text())
    bad["cars"]["T1.car1"]["comfort"]["report"]["en12299"]["n_blocks"] = "two"
    msgs = [e.message for e in _validator("summary").iter_errors(bad)]
    assert any("'two' is not of type 'integer'" in m for m in msgs), msgs


def test_a_skipped_comfort_reads_as_its_reason_and_writes_back_unchanged():
    data = _minimal_summary("1.0")
    data["cars"]["T1.car1"] = {"train": "T1", "speed_m_s": 100.0, "track": 1, "x_start_m": -100.0,
                               "contacts": [1, 2], "comfort": {"skipped": "nothing recorded"}}
    typed = result_types.from_obj(result_types.RunSummary, data)
    assert typed.cars["T1.car1"].comfort.skipped == "nothing recorded"
    assert typed.cars["T1.car1"].comfort.report is None
    assert result_types.to_obj(typed) == data


def test_published_schemas_are_generated_from_the_types():
    """docs/schema/*.schema.json are what `python -m sft_harness.result_types docs/schema` writes."""
    for kind in ("summary", "study"):
        path = SCHEMA_DIR / f"{kind}.schema.json"
        assert path.exists(), f"{path} missing: python -m sft_harness.result_types docs/schema"
        assert path.read_text() == result_types.schema_text(kind), \
            f"{path} is stale: regenerate with python -m sft_harness.result_types docs/schema"


def _minimal_summary(version: str | None) -> dict:
    run = {"name": "x", "status": "ok", "error": None, "failed_at_s": None, "start_time_s": 0.0, "duration_s": 1.0,
           "step_s": 0.01, "steps": 100, "coupling": "jacobi", "record_rate_hz": 100.0, "wall_s": 0.1, "loop_s": 0.1,
           "realtime_ratio": 10.0, "tunnel": "rigid track stand-in", "irregularity_applied_by": None, "notes": []}
    d = {"run": run, "cars": {}, "tunnel": {}, "checks": [], "independent_checks": {}, "passed": True}
    if version is not None:
        d["format_version"] = version
    return d


def test_a_newer_major_version_is_refused_with_a_clear_message(tmp_path):
    p = tmp_path / "summary.json"
    p.write_text(json.dumps(_minimal_summary("2.0")))
    with pytest.raises(FormatError, match=r"format_version 2\.0 is newer than this sft-harness reads \(1\.0\);"
                                          r" upgrade sft-harness"):
        result_types.read_summary(p)
    s = tmp_path / "study.json"
    s.write_text(json.dumps({"format_version": "3.1", "name": "x"}))
    with pytest.raises(FormatError, match="newer than this sft-harness reads"):
        result_types.read_study(s)


def test_the_report_refuses_a_study_of_a_newer_major_version(tmp_path):
    (tmp_path / "study.json").write_text(json.dumps({"format_version": "2.0", "name": "x", "cases": []}))
    with pytest.raises(FormatError, match="newer than this sft-harness reads"):
        report.write_report(tmp_path)


def test_a_newer_minor_version_is_read_and_its_new_keys_kept(tmp_path):
    d = _minimal_summary("1.4")
    d["run"]["new_in_1_4"] = 7
    d["added"] = {"a": 1}
    p = tmp_path / "summary.json"
    p.write_text(json.dumps(d, indent=2) + "\n")
    typed = result_types.read_summary(p)
    assert typed.run.extra == {"new_in_1_4": 7} and typed.extra == {"added": {"a": 1}}
    assert json.loads(result_types.summary_text(typed)) == d   # nothing lost, the version as read


def test_a_file_without_a_version_is_read_as_1_0_and_a_missing_key_is_named(tmp_path):
    p = tmp_path / "summary.json"
    p.write_text(json.dumps(_minimal_summary(None)))
    typed = result_types.read_summary(p)
    assert typed.format_version is None and "format_version" in typed.absent
    d = _minimal_summary("1.0")
    del d["run"]["coupling"]
    p.write_text(json.dumps(d))
    with pytest.raises(FormatError, match=r"summary.json.run: has no 'coupling'"):
        result_types.read_summary(p)
