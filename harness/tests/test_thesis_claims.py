"""The thesis' numbers in one data file (thesis_claims.toml): every claim a section reads
exists and has a unit and a place in the thesis, every claim in the file is read by
some section, and the sections hold no copy of them. No FMU needed."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import sft_harness
from sft_harness import thesis_claims
from sft_harness.thesis_claims import CLAIMS

PKG = Path(sft_harness.__file__).parent
#: The modules that compare with the thesis
READERS = sorted(PKG.glob("sections/*.py")) + [PKG / "cases.py", PKG / "report.py"]
_USE = re.compile(r"""CLAIMS(?:\.value\(|\[)\s*["']([A-Za-z0-9_.]+)["']""")


def _used() -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for p in READERS:
        for key in _USE.findall(p.read_text()):
            out.setdefault(key, []).append(p.name)
    return out


def test_every_claim_a_section_reads_exists_with_unit_and_place():
    used = _used()
    assert len(used) >= 30, sorted(used)  # the scan finds the readers (not an empty pass)
    missing = sorted(k for k in used if k not in CLAIMS)
    assert not missing, f"read but not in thesis_claims.toml: {missing}"
    for key in used:
        c = CLAIMS[key]
        assert c.unit.strip() and c.where.strip(), key
        assert re.search(r"(Sections?|Tables?|Figs?\.|eqs?\.)\s*\d", c.where), (key, c.where)


def test_every_claim_in_the_file_is_read_by_a_section():
    used = _used()
    unused = sorted(c.key for c in CLAIMS if c.key not in used)
    assert not unused, f"in thesis_claims.toml but read by no section: {unused}"


def test_tolerances_come_with_their_kind_and_are_used_as_agrees():
    with_tol = [c for c in CLAIMS if c.tolerance is not None]
    assert len(with_tol) >= 5
    assert all(c.tolerance_kind in ("relative", "absolute", "ratio") for c in with_tol)
    assert CLAIMS["damping.primary_change"].agrees(0.2) and not CLAIMS["damping.primary_change"].agrees(-0.3)
    with pytest.raises(ValueError, match="has no tolerance"):
        CLAIMS["load_cases.static_heave"].agrees(0.0)


def test_the_sections_hold_no_copy_of_the_thesis_tables():
    """The numbers of Tables 5.5, 6.4 and 7.3 appear only in the data file."""
    for p in READERS:
        text = p.read_text()
        for literal in ("0.7436", "0.6780", "0.7445", "0.6789", "0.427, 0.436", "0.292, 0.305", "6.57e7, 6.97e7",
                        "41.56, 41.56", "0.014, 2: 0.013"):
            assert literal not in text, (p.name, literal)


def test_an_unknown_claim_names_the_nearest_and_a_claim_without_unit_is_refused(tmp_path):
    with pytest.raises(KeyError, match="did you mean 'load_cases.static_heave'"):
        CLAIMS["load_cases.static_heav"]
    bad = tmp_path / "claims.toml"
    bad.write_text('[thesis]\ntitle = "t"\nkind = "k"\n[a.b]\nvalue = 1.0\nwhere = "Table 1.1"\n')
    with pytest.raises(ValueError, match=r"\[a.b\] has no unit"):
        thesis_claims.load(bad)


def test_the_citation_is_the_thesis_title():
    assert CLAIMS.title == ("Dynamic Fluid-Structure-Vehicle-Interaction Analysis for Submerged Floating Tunnels:"
                            " a Comfort Assessment")
    for p in READERS:
        assert "shared/thesis.txt" not in p.read_text(), p.name
