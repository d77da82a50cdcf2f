"""The harness' import contract (pyproject.toml, [tool.importlinter]): its layers, the
sections' own layers, and no circle among any package's modules, checked by import-linter."""

import subprocess
import sys
from pathlib import Path

HARNESS = Path(__file__).resolve().parents[1]


def test_the_import_contract_is_kept():
    lint = Path(sys.executable).with_name("lint-imports")
    r = subprocess.run([str(lint), "--no-cache"], cwd=HARNESS, capture_output=True, text=True, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "3 kept, 0 broken" in out, out


def test_a_circle_breaks_the_contract(tmp_path):
    """The contract can fail: a copy of the package where a low module imports the report."""
    import shutil

    pkg = tmp_path / "sft_harness"
    shutil.copytree(HARNESS / "sft_harness", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    (pkg / "config.py").write_text((pkg / "config.py").read_text() + "\nfrom . import report  # noqa\n")
    shutil.copy(HARNESS / "pyproject.toml", tmp_path / "pyproject.toml")
    lint = Path(sys.executable).with_name("lint-imports")
    r = subprocess.run([str(lint), "--no-cache"], cwd=tmp_path, capture_output=True, text=True, timeout=300,
                       env={"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"})
    out = r.stdout + r.stderr
    assert r.returncode != 0, out
    assert "sft_harness.config is not allowed to import sft_harness.report" in out, out
