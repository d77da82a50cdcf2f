"""Case labels and what the runner may delete; the study modules' import layers.

A label becomes the case's folder name (:func:`sft_harness.study_definition.folder_name`):
safe, readable, never empty, never "." or ".."; two labels that give one folder name are
an error before anything runs; and nothing the runner deletes lies outside the folder
that owns it (:func:`sft_harness.study_case.remove_inside`). The property tests run a
bounded number of examples from a fixed seed. No FMU is needed (the cases here fail at
their configuration, which is when the runner has already cleared their folders).
"""

from __future__ import annotations

import ast
import textwrap
from pathlib import Path

import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as S

from sft_harness import cli
from sft_harness.study_case import UnsafeRemoval, remove_inside
from sft_harness.study_definition import MAX_NAME_BYTES, SECTIONS, StudyError, folder_name, parse_study

PACKAGE = Path(cli.__file__).parent
BOUNDED = settings(max_examples=300, deadline=None, derandomize=False, database=None)


def _study_file(tmp_path: Path, values: list[str]) -> Path:
    """A study whose cases are named by `values` alone and fail at their configuration."""
    f = tmp_path / "labels.toml"
    quoted = ", ".join('"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"' for v in values)
    f.write_text(textwrap.dedent(f"""\
        name = "labels"
        base = "lc1"
        label = "{{x}}"
        [set]
        "run.duraton" = 1.0
        [axes]
        x = [{quoted}]
        """))
    return f


def test_labels_that_sanitise_to_nothing_or_dots_delete_nothing_outside_their_folder(tmp_path, capsys):
    out = tmp_path / "out"
    (out / "keep").mkdir(parents=True)
    (out / "keep" / "file.txt").write_text("precious")
    (out / "cases" / "other").mkdir(parents=True)
    (out / "cases" / "other" / "x").write_text("another case")
    f = _study_file(tmp_path, ["..", ".", "", "é", "a/../b", "/"])
    argv = ["study", "run", str(f), "--out", str(out), "--jobs", "1", "--quiet", "--no-report"]
    assert cli.main(argv) == 1          # every case fails at its configuration (run.duraton)
    capsys.readouterr()
    assert (out / "keep" / "file.txt").read_text() == "precious"
    assert (out / "cases" / "other" / "x").read_text() == "another case"
    names = sorted(p.name for p in (out / "cases").iterdir())
    expected = sorted([folder_name(x) for x in ["..", ".", "", "é", "a/../b", "/"]] + ["other"])
    assert names == expected and "é" in names and "a_.._b" in names
    for n in names:
        if n != "other":
            assert (out / "cases" / n / "error.txt").exists(), n
    assert (out / "study.toml").exists() and (out / "study.json").exists()


def test_labels_that_give_one_folder_are_an_error_before_anything_runs(tmp_path, capsys):
    for values in (["a/b", "a_b"], ["Storm", "storm"], ["x", "x "]):
        with pytest.raises(StudyError, match=r"unique as folder names.*all name the folder"):
            parse_study({"base": "thesis", "label": "{v}", "axes": {"v": values}})
    out = tmp_path / "out"
    assert cli.main(["study", "run", str(_study_file(tmp_path, ["a/b", "a_b"])), "--out", str(out)]) == 2
    assert "'a/b' and 'a_b' all name the folder 'a_b'" in capsys.readouterr().err
    assert not out.exists()


def test_the_shipped_labels_are_their_own_folder_names():
    # ASCII labels of the shipped studies keep the names they had (results stay where they are)
    for text in ("lc1-v100", "still-c1-v100-meet-mid", "h4.5", "L1km-car", "a_b", "x+y"):
        assert folder_name(text) == text
    assert folder_name("lc 1/v 100") == "lc_1_v_100"


def test_remove_inside_refuses_whatever_is_not_inside_its_owner(tmp_path):
    owner = tmp_path / "cases"
    (owner / "a" / "deep").mkdir(parents=True)
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "f").write_text("keep")
    (owner / "link").symlink_to(outside, target_is_directory=True)
    for bad in (owner / "..", owner / ".", owner, tmp_path, owner / "link" / "f", Path("/")):
        with pytest.raises(UnsafeRemoval, match="refusing to delete"):
            remove_inside(bad, owner, ignore_errors=True)
    remove_inside(owner / "link", owner)       # the link goes, not what it points to
    assert not (owner / "link").exists() and (outside / "f").read_text() == "keep"
    remove_inside(owner / "a", owner)
    assert not (owner / "a").exists() and owner.is_dir()
    remove_inside(owner / "missing", owner)    # nothing there: nothing to do


# ------------------------------------------------------------------- property tests

@seed(20261218)
@BOUNDED
@given(S.text(max_size=300))
def test_any_text_gives_a_safe_stable_name_inside_the_study_folder(text):
    name = folder_name(text)
    assert name and name not in (".", "..") and not name.startswith(".")
    assert "/" not in name and "\x00" not in name and "\\" not in name
    assert len(name.encode()) <= MAX_NAME_BYTES
    name.encode("utf-8")                       # no lone surrogates: a valid file name
    assert folder_name(text) == name           # stable
    assert folder_name(name) == name           # a name is its own name
    root = Path("/study/cases")
    assert (root / name).parent == root and ".." not in Path(name).parts


@seed(20261219)
@BOUNDED
@given(S.lists(S.text(max_size=40), min_size=1, max_size=8, unique=True))
def test_a_study_of_any_labels_has_distinct_folders_or_says_which_clash(values):
    try:
        st = parse_study({"base": "thesis", "label": "{v}", "axes": {"v": values}})
    except StudyError as e:
        assert "all name the folder" in str(e)
        names = [folder_name(v).casefold() for v in values]
        assert len(set(names)) < len(names)    # refused only when two really clash
        return
    names = [c.label for c in st.cases]
    assert names == [folder_name(v) for v in values]
    assert len({n.casefold() for n in names}) == len(names)


# ------------------------------------------------------------------- import layers

STUDY_SIDE = ["study_definition", "study_summary", "study_case", "study_runner", "cluster"]
ABOVE = {"report", "suite", "cli", "study", "sections", "__main__"}


def _imports(module: str) -> set[str]:
    """The sft_harness modules `module` imports anywhere (module level or in a function)."""
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level >= 1:
            if node.module:
                out.add(node.module.split(".")[0])
            else:
                out.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name.split(".")[1] for a in node.names if a.name.startswith("sft_harness."))
    return out


def test_the_study_side_never_imports_the_report_the_sections_the_suite_or_the_command_line():
    for m in STUDY_SIDE:
        assert not (_imports(m) & ABOVE), f"{m} imports {sorted(_imports(m) & ABOVE)}"
    # the runner and the cluster backend: the runner may use the backend, never the reverse
    assert "study_runner" not in _imports("cluster")
    for low in ("study_definition", "study_summary", "study_case"):
        assert not (_imports(low) & {"study_runner", "cluster"}), low
    assert "study_runner" not in _imports("study_case") and "study_case" not in _imports("study_summary")


def test_the_sections_import_the_summaries_never_the_runner():
    for p in sorted((PACKAGE / "sections").glob("*.py")):
        tree = ast.parse(p.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 2:
                names = {node.module} if node.module else {a.name for a in node.names}
                assert not names & {"study", "study_runner", "cluster", "suite", "cli"}, f"{p.name}: {names}"


def test_the_section_names_a_study_may_give_are_the_report_sections():
    from sft_harness.sections import MODULES

    assert SECTIONS == set(MODULES) | {"load_cases"}
