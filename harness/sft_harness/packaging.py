"""Build the FMUs' release binaries and package them as .fmu archives.

Runs with the standard library only, so it works before any virtual
environment exists::

    python3 harness/sft_harness/packaging.py            # every FMU
    python3 harness/sft_harness/packaging.py SftTrainCar

Each archive holds ``modelDescription.xml`` (copied from ``modelDescription/``),
``binaries/linux64/<modelIdentifier>.so``, ``documentation/index.html`` (the
variable list, generated from the XML) and ``resources/`` (the files under
``src/<crate>/resources`` if any). Entries are written with forward slashes,
in a stable order and with a fixed timestamp, so the same inputs give the
same archive. Beside each archive goes ``<modelIdentifier>_OspModelDescription.xml``
(from ``modelDescription/``): its OSP interface description, where OSP tools
(libcosim) look for it.
"""

from __future__ import annotations

import argparse
import html
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: modelIdentifier -> cargo package
FMUS = {
    "SftTrainCar": "sft-train-car",
    "SftTunnel": "sft-tunnel",
}

_EPOCH = (2020, 1, 1, 0, 0, 0)


class PackagingError(RuntimeError):
    pass


def target_dir() -> Path:
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def build_release(packages: list[str]) -> None:
    cmd = ["cargo", "build", "--release", "--locked" if (ROOT / "Cargo.lock").exists() else "--quiet"]
    for p in packages:
        cmd += ["-p", p]
    print("+", " ".join(cmd), flush=True)
    done = subprocess.run(cmd, cwd=ROOT)
    if done.returncode != 0:
        raise PackagingError(f"cargo build failed for {', '.join(packages)} (exit {done.returncode})")


def documentation(md_path: Path) -> str:
    """A readable page listing every variable of the modelDescription."""
    root = ET.parse(md_path).getroot()
    rows = []
    for sv in root.iter("ScalarVariable"):
        t = sv[0]
        rows.append(
            "<tr>"
            + "".join(
                f"<td>{html.escape(x or '')}</td>"
                for x in (
                    sv.get("name"),
                    sv.get("causality", "local"),
                    sv.get("variability", "continuous"),
                    t.tag,
                    t.get("unit"),
                    t.get("start"),
                    sv.get("description"),
                )
            )
            + "</tr>"
        )
    name = html.escape(root.get("modelName", ""))
    return (
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{name}</title>"
        "<style>body{font-family:sans-serif}td,th{border:1px solid #ccc;padding:2px 6px}"
        "table{border-collapse:collapse}</style></head><body>"
        f"<h1>{name}</h1><p>{html.escape(root.get('description', ''))}</p>"
        f"<p>FMI 2.0 Co-Simulation, GUID <code>{html.escape(root.get('guid', ''))}</code>. "
        "The port contract is described in the project's README.</p>"
        "<table><tr><th>name</th><th>causality</th><th>variability</th><th>type</th>"
        "<th>unit</th><th>start</th><th>description</th></tr>"
        + "".join(rows)
        + "</table></body></html>\n"
    )


def package(model: str, out_dir: Path) -> Path:
    crate = FMUS[model]
    md = ROOT / "modelDescription" / f"{model}.xml"
    lib = target_dir() / "release" / f"lib{crate.replace('-', '_')}.so"
    if not md.exists():
        raise PackagingError(f"{md} does not exist")
    if not lib.exists():
        raise PackagingError(f"{lib} does not exist: build it with cargo build --release -p {crate}")
    entries: dict[str, bytes] = {
        "modelDescription.xml": md.read_bytes(),
        f"binaries/linux64/{model}.so": lib.read_bytes(),
        "documentation/index.html": documentation(md).encode(),
    }
    resources = ROOT / "src" / crate.removeprefix("sft-") / "resources"
    if resources.is_dir():
        for f in sorted(resources.rglob("*")):
            if f.is_file():
                entries["resources/" + f.relative_to(resources).as_posix()] = f.read_bytes()
    else:
        # An empty resources folder, so hosts that pass it find it.
        entries["resources/"] = b""
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / f"{model}.fmu"
    tmp = target.with_suffix(".fmu.tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name in sorted(entries):
            info = zipfile.ZipInfo(name, date_time=_EPOCH)
            info.external_attr = (0o755 if name.endswith(".so") else 0o644) << 16
            info.compress_type = zipfile.ZIP_STORED if name.endswith("/") else zipfile.ZIP_DEFLATED
            z.writestr(info, entries[name])
    tmp.replace(target)
    osp = ROOT / "modelDescription" / f"{model}_OspModelDescription.xml"
    if osp.exists():
        (out_dir / osp.name).write_bytes(osp.read_bytes())
    return target


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("models", nargs="*", metavar="MODEL", help=f"FMUs to package: {', '.join(FMUS)} (default: all)")
    ap.add_argument("--out", type=Path, default=ROOT / "dist", help="output folder (default: dist/)")
    ap.add_argument("--no-build", action="store_true", help="package the binaries already built")
    a = ap.parse_args(argv)
    models = a.models or list(FMUS)
    unknown = [m for m in models if m not in FMUS]
    if unknown:
        ap.error(f"unknown FMU {', '.join(unknown)}; known: {', '.join(FMUS)}")
    try:
        if not a.no_build:
            build_release([FMUS[m] for m in models])
        for m in models:
            print(f"wrote {package(m, a.out)}")
    except PackagingError as e:
        print(f"packaging: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
