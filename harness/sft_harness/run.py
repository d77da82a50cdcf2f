"""One run: from a configuration to a results folder.

:func:`plan` checks everything that can be checked before an FMU is instantiated (the
configuration's keys, every FMU parameter against its modelDescription, every vehicle
against the port contract, the contact count, which side applies the irregularity) and
places the cars; :func:`execute` opens the FMUs (freeing every instance in the end),
runs the master and returns the recording; :func:`run` does both, evaluates comfort and
serviceability (:mod:`sft_harness.evaluate`) and writes the folder
(:mod:`sft_harness.results`), also when the run fails part-way.
"""

from __future__ import annotations

import contextlib
import math
import shutil
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from fmpy import extract, read_model_description

from . import config as cfgmod
from . import ports
from .config import Config, ConfigError
from .fmu import FmiCallError, open_slave
from .master import UNUSED_CONTACT_X, FmuParticipant, Master, MasterError, Recording
from .standins import RigidTrack


@dataclass
class CarPlan:
    """One vehicle instance: where it starts, how it moves, which contacts it uses."""

    label: str
    train: str
    index: int
    vehicle: str
    speed: float
    x_start: float
    track: int
    contacts: list[int]
    entry_time: float
    window: tuple[float, float]
    parameters: dict[str, Any]


@dataclass
class Plan:
    """Everything a run needs, resolved; :meth:`resolved` is written with the results."""

    config: Config
    tunnel_fmu: Path | None
    tunnel_md: Any
    tunnel_names: dict[str, str]
    tunnel_parameters: dict[str, Any]
    length: float
    vehicle_fmus: dict[str, Path]
    vehicle_mds: dict[str, Any]
    vehicle_checks: dict[str, ports.PortCheck]
    cars: list[CarPlan]
    irregularity_side: str
    t0: float
    h: float
    n_steps: int
    record_every: int
    n_contacts: int
    notes: list[str] = field(default_factory=list)

    @property
    def duration(self) -> float:
        return self.n_steps * self.h

    @property
    def rigid(self) -> bool:
        return self.tunnel_fmu is None

    def resolved(self) -> dict[str, Any]:
        """The configuration as run: presets expanded, defaults filled, FMUs located,
        every car placed. It runs again as it is (``sft run config.toml``)."""
        c = self.config.to_dict()
        c["run"]["duration"] = self.duration
        c["tunnel"]["fmu"] = str(self.tunnel_fmu) if self.tunnel_fmu else cfgmod.RIGID
        c["tunnel"]["parameters"] = dict(self.tunnel_parameters)
        for name, path in self.vehicle_fmus.items():
            c["vehicles"][name]["fmu"] = str(path)
        c["track"]["applied_by"] = self.irregularity_side
        for tr in c["trains"]:
            first = next(cp for cp in self.cars if cp.train == tr["name"])
            tr["x_start"] = first.x_start
        sources = c.pop("sources")
        return {"description": f"resolved from {' <- '.join(sources)}", **c,
                "resolved": {"length_m": self.length, "steps": self.n_steps,
                             "record_every": self.record_every,
                             "irregularity_applied_by": self.irregularity_side,
                             "tunnel_guid": getattr(self.tunnel_md, "guid", ""),
                             "vehicle_guids": {k: md.guid for k, md in self.vehicle_mds.items()},
                             "cars": [asdict(cp) for cp in self.cars], "notes": self.notes}}


# --------------------------------------------------------------------------------------
# Planning
# --------------------------------------------------------------------------------------


def _read_md(path: Path, what: str):
    if not path.exists():
        hint = " (build it with `make fmus`)" if path.parent.name == "dist" else ""
        raise ConfigError(f"{what}: FMU {path} does not exist{hint}")
    try:
        return read_model_description(str(path))
    except Exception as e:  # fmpy raises plain exceptions for broken archives
        raise ConfigError(f"{what}: cannot read the modelDescription of {path}: {e}") from None


def _vehicle_reserved(names: dict[str, str]) -> dict[str, str]:
    why = {"speed": "set it as [[trains]] speed", "x_start": "set it as [[trains]] x_start or entry_time",
           "irregularity.kind": "describe the irregularity in [track]",
           "irregularity.amplitude": "describe the irregularity in [track]",
           "irregularity.wavelength": "describe the irregularity in [track]"}
    return {names.get(k, k): v for k, v in why.items()}


def _tunnel_reserved(n_contacts: int) -> dict[str, str]:
    out = {k: "describe the irregularity in [track]" for k in ports.TUNNEL_IRREGULARITY_PARAMETERS}
    for j in range(1, n_contacts + 1):
        out[ports.contact_track_name(j)] = "set the train's track in [[trains]] track"
    return out


def _start_value(md, name: str) -> float:
    v = next(v for v in md.modelVariables if v.name == name)
    return float(v.start)


def plan(cfg: Config) -> Plan:
    """Check the configuration against the FMUs and place every car; raises
    :class:`ConfigError` (bad configuration or parameter) or
    :class:`ports.PortContractError` (a vehicle that does not meet the contract)."""
    notes: list[str] = []
    # vehicles
    vehicle_fmus, vehicle_mds, checks, vparams = {}, {}, {}, {}
    used = {tr.vehicle for tr in cfg.trains}
    for name in sorted(used):
        vt = cfg.vehicles[name]
        path = cfgmod.fmu_path(vt.fmu, cfg.base_dirs.get(f"vehicles.{name}"))
        md = _read_md(path, f"[vehicles.{name}]")
        chk = ports.check_vehicle(md, str(path), vt.names, assume_si=vt.assume_si)
        if not chk.ok:
            raise ports.PortContractError(chk)
        notes += [f"warning: {w}" for w in chk.warnings] + chk.conversions
        vehicle_fmus[name], vehicle_mds[name], checks[name] = path, md, chk
        vparams[name] = cfgmod.check_parameters(md, vt.parameters, f"[vehicles.{name}.parameters]",
                                                _vehicle_reserved(chk.names))
    # tunnel
    t = cfg.tunnel
    if t.fmu == cfgmod.RIGID:
        if t.parameters:  # e.g. inherited from a tunnel preset (rigid = thesis + fmu = "rigid")
            notes.append(f"the rigid track takes no parameters (only [tunnel] length):"
                         f" [tunnel.parameters] {', '.join(sorted(t.parameters))} ignored")
        tunnel_fmu, tunnel_md, tnames, tparams, length = None, None, {}, {}, t.length
        n_contacts = ports.MAX_CONTACTS
    else:
        tunnel_fmu = cfgmod.fmu_path(t.fmu, cfg.base_dirs.get("tunnel"))
        tunnel_md = _read_md(tunnel_fmu, "[tunnel]")
        tchk = ports.check_tunnel(tunnel_md, str(tunnel_fmu))
        if not tchk.ok:
            raise ports.PortContractError(tchk)
        tnames, n_contacts = tchk.names, tchk.n_contacts
        tparams = cfgmod.check_parameters(tunnel_md, t.parameters, "[tunnel.parameters]",
                                          _tunnel_reserved(n_contacts))
        length = float(tparams.get(ports.TUNNEL_LENGTH, _start_value(tunnel_md, ports.TUNNEL_LENGTH)))
    # irregularity side
    irr = cfg.track
    side = irr.applied_by
    all_can = all(checks[n].can_apply_irregularity for n in used)
    if side == "auto":
        side = "vehicle" if all_can else "tunnel"
    if side == "vehicle" and not all_can:
        cannot = [n for n in used if not checks[n].can_apply_irregularity]
        raise ConfigError(f"[track] applied_by = \"vehicle\": vehicle(s) {', '.join(cannot)} have no"
                          " irregularity.kind/amplitude/wavelength parameters; use \"tunnel\" or \"auto\"")
    if irr.irregularity == "none":
        notes.append("smooth rail: no irregularity applied")
    else:
        notes.append(f"track irregularity ({irr.irregularity}, r0 = {irr.amplitude:g} m, gamma0 ="
                     f" {irr.wavelength:g} m) applied by the {side}"
                     + (" along the whole line, approaches included" if side == "vehicle" else " on [0, L] only"))
    # time grid
    r = cfg.run
    h, t0 = r.step, r.start_time
    every = cfgmod.record_every(h, r.record_rate)
    # cars
    cars, next_contact = [], 1
    for tr in cfg.trains:
        v = tr.speed
        entry_shore = 0.0 if v > 0 else length
        x_lead = tr.x_start if tr.x_start is not None else entry_shore - v * (tr.entry_time - t0)
        t_entry = t0 + (entry_shore - x_lead) / v
        n_w = checks[tr.vehicle].n_contacts
        extra = cfgmod.check_parameters(vehicle_mds[tr.vehicle], tr.parameters,
                                        f"[[trains]] {tr.name} parameters",
                                        _vehicle_reserved(checks[tr.vehicle].names))
        if "n_wheels" in {**vparams[tr.vehicle], **extra}:
            n_w = int({**vparams[tr.vehicle], **extra}["n_wheels"])
        for i in range(tr.cars):
            offset = i * tr.car_length
            x0 = x_lead - offset if v > 0 else x_lead + offset
            te = t_entry + offset / abs(v)
            ids = list(range(next_contact, next_contact + n_w))
            next_contact += n_w
            cars.append(CarPlan(label=f"{tr.name}.car{i + 1}", train=tr.name, index=i + 1,
                                vehicle=tr.vehicle, speed=v, x_start=x0, track=tr.track, contacts=ids,
                                entry_time=te, window=(te, te + length / abs(v)),
                                parameters={**vparams[tr.vehicle], **extra}))
    if next_contact - 1 > n_contacts:
        raise ConfigError(f"[[trains]]: {next_contact - 1} wheels in all, but the tunnel has"
                          f" {n_contacts} contacts (interface.md: 4 wheels x 8 cars)")
    if isinstance(r.duration, str):
        t_end = max(cp.window[1] + tr_len(cfg, cp) / abs(cp.speed) for cp in cars) + r.tail
        duration = t_end - t0
    else:
        duration = r.duration
    n_steps = max(1, math.ceil(duration / h - 1e-9))
    n_steps = math.ceil(n_steps / every) * every
    return Plan(config=cfg, tunnel_fmu=tunnel_fmu, tunnel_md=tunnel_md, tunnel_names=tnames,
                tunnel_parameters=tparams, length=length, vehicle_fmus=vehicle_fmus,
                vehicle_mds=vehicle_mds, vehicle_checks=checks, cars=cars, irregularity_side=side,
                t0=t0, h=h, n_steps=n_steps, record_every=every, n_contacts=n_contacts, notes=notes)


def tr_len(cfg: Config, cp: CarPlan) -> float:
    """The length a car occupies behind its leading wheel (its train's car_length)."""
    return next(t.car_length for t in cfg.trains if t.name == cp.train)


# --------------------------------------------------------------------------------------
# Start values
# --------------------------------------------------------------------------------------


def vehicle_start_values(p: Plan, cp: CarPlan) -> dict[str, Any]:
    names = p.vehicle_checks[cp.vehicle].names
    sv = dict(cp.parameters)
    sv[names["speed"]] = cp.speed
    sv[names["x_start"]] = cp.x_start
    if p.vehicle_checks[cp.vehicle].can_apply_irregularity:
        irr = p.config.track
        on = p.irregularity_side == "vehicle" and irr.irregularity != "none"
        sv[names["irregularity.kind"]] = cfgmod.IRREGULARITIES[irr.irregularity] if on else 0
        sv[names["irregularity.amplitude"]] = irr.amplitude
        sv[names["irregularity.wavelength"]] = irr.wavelength
    return sv


def tunnel_start_values(p: Plan) -> dict[str, Any]:
    if p.rigid:
        return {}
    irr = p.config.track
    on = p.irregularity_side == "tunnel" and irr.irregularity != "none"
    sv = dict(p.tunnel_parameters)
    sv["irregularity.applied_by_tunnel"] = on
    sv["irregularity.kind"] = cfgmod.IRREGULARITIES[irr.irregularity] if on else 0
    sv["irregularity.amplitude"] = irr.amplitude
    sv["irregularity.wavelength"] = irr.wavelength
    used = {j for cp in p.cars for j in cp.contacts}
    for cp in p.cars:
        for j in cp.contacts:
            sv[ports.contact_track_name(j)] = cp.track
    for j in range(1, p.n_contacts + 1):
        if j not in used:
            sv[ports.contact_name(j, "x")] = UNUSED_CONTACT_X
            for s in ("vx", "Fz", "Fy"):
                sv[ports.contact_name(j, s)] = 0.0
    return sv


# --------------------------------------------------------------------------------------
# Executing
# --------------------------------------------------------------------------------------


def _real_outputs(md) -> list[str]:
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def tunnel_recorded(md, used: list[int]) -> list[str]:
    """Tunnel outputs recorded every point: the used contacts' rail state first, in the
    order of the vehicles' wheel inputs (the master hands that slice to the vehicles as
    it is), then every other Real output but the contacts' and the profile's (the
    profile's envelopes are running extremes: read once at the end)."""
    contact = [ports.contact_name(j, s) for j in used for s in ports.routed_pairs(ports.TUNNEL)]
    rest = [n for n in _real_outputs(md)
            if not n.startswith("contact[") and ports.parse_profile(n) is None]
    return contact + rest


def vehicle_recorded(md, check: ports.PortCheck) -> tuple[list[str], list[str]]:
    """(FMU names, labels): the wheels' outputs, the carbody outputs under our names,
    then every other Real output."""
    n = check.n_contacts
    wheels = [ports.wheel_name(k, s) for k in range(1, n + 1) for s in ports.routed_pairs(ports.VEHICLE)]
    body_theirs = [check.names[b] for b in ports.VEHICLE_OUTPUT_NAMES]
    taken = set(wheels) | set(body_theirs)
    rest = [x for x in _real_outputs(md) if x not in taken]
    return wheels + body_theirs + rest, wheels + list(ports.VEHICLE_OUTPUT_NAMES) + rest


@dataclass
class Outcome:
    """A finished or failed run: the recording, final snapshots, timing, the error."""

    plan: Plan
    recording: Recording | None
    final_tunnel: dict[str, Any] = field(default_factory=dict)
    #: the tunnel's profile outputs right after initialization (the static shape the
    #: dynamic envelopes are measured from)
    start_tunnel: dict[str, Any] = field(default_factory=dict)
    final_vehicles: list[dict[str, Any]] = field(default_factory=list)
    wall_s: float = 0.0
    loop_s: float = 0.0
    error: str | None = None
    failed_at: float | None = None
    timing: Any = None


@contextlib.contextmanager
def _extracted(paths):
    """Each FMU extracted once, however many instances use it."""
    tmp = tempfile.mkdtemp(prefix="sft-run-")
    try:
        yield {p: extract(str(p), str(Path(tmp) / f"{i}")) for i, p in enumerate(sorted(set(paths)))}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def rigid_track_for(p: Plan, used: list[int]) -> RigidTrack:
    """The rigid-track stand-in of a plan whose tunnel is "rigid"."""
    irr = p.config.track
    return RigidTrack(used, p.length, irregularity=irr.irregularity if p.irregularity_side == "tunnel" else "none",
                      amplitude=irr.amplitude, wavelength=irr.wavelength)


def execute(p: Plan, progress=None, profile: bool = False, tunnel_factory=None) -> Outcome:
    """Open every FMU, run the master, read the final snapshots; FMU instances are freed
    whatever happens. A failure comes back in the outcome, with the points recorded.

    For a plan without a tunnel FMU ("rigid"), `tunnel_factory(plan, used_contacts)`
    may supply another Python participant in place of the rigid track."""
    start = time.perf_counter()
    used = [j for cp in p.cars for j in cp.contacts]
    out = Outcome(plan=p, recording=None)
    paths = list(p.vehicle_fmus.values()) + ([p.tunnel_fmu] if p.tunnel_fmu else [])
    with _extracted(paths) as unzipped, contextlib.ExitStack() as stack:
        try:
            if p.rigid:
                tunnel = (tunnel_factory or rigid_track_for)(p, used)
                tunnel_final_names: list[str] = []
            else:
                ts = stack.enter_context(open_slave(p.tunnel_fmu, "tunnel", unzip_dir=unzipped[p.tunnel_fmu],
                                                          md=p.tunnel_md))
                tunnel_in = [ports.contact_name(j, s) for j in used for s in ports.routed_pairs(ports.VEHICLE)]
                tunnel = FmuParticipant(ts, tunnel_recorded(p.tunnel_md, used), tunnel_in)
                tunnel_final_names = [v.name for v in p.tunnel_md.modelVariables
                                      if v.causality in ("output", "calculatedParameter")
                                      and not v.name.startswith("contact[")]
            vehicles = []
            for cp in p.cars:
                md, chk = p.vehicle_mds[cp.vehicle], p.vehicle_checks[cp.vehicle]
                vs = stack.enter_context(open_slave(p.vehicle_fmus[cp.vehicle], cp.label,
                                                    unzip_dir=unzipped[p.vehicle_fmus[cp.vehicle]], md=md))
                theirs, labels = vehicle_recorded(md, chk)
                n = len(cp.contacts)
                theirs = [x for x in theirs if not _wheel_beyond(x, n)]
                labels = [x for x in labels if not _wheel_beyond(x, n)]
                fp = FmuParticipant(vs, theirs, [ports.wheel_name(k, s) for k in range(1, n + 1)
                                                 for s in ports.routed_pairs(ports.TUNNEL)], units=chk.scales)
                fp.labels = labels
                vehicles.append(fp)
            m = Master(tunnel, vehicles, [cp.contacts for cp in p.cars], t0=p.t0, h=p.h,
                       n_steps=p.n_steps, record_every=p.record_every, coupling=p.config.run.coupling,
                       average=ports.VEHICLE_OUTPUT_NAMES)
            m.initialize(tunnel_start_values(p), [vehicle_start_values(p, cp) for cp in p.cars])
            if tunnel_final_names:
                out.start_tunnel = tunnel.read([n for n in tunnel_final_names if ports.parse_profile(n)])
            loop_start = time.perf_counter()
            try:
                out.recording = m.run(progress=progress, profile=profile)
            finally:
                out.loop_s = time.perf_counter() - loop_start
                out.timing = m.timing
            if tunnel_final_names:
                out.final_tunnel = tunnel.read(tunnel_final_names)
            for v, cp in zip(vehicles, p.cars):
                md = p.vehicle_mds[cp.vehicle]
                # the latched contact flag and the vehicle's calculated parameters (natural
                # frequencies, damping ratios: the report sets them beside the thesis' tables)
                names = [x.name for x in md.modelVariables if x.name == "contact_lost_latched"
                         or (x.causality == "calculatedParameter" and x.type in ("Real", "Integer", "Boolean"))]
                out.final_vehicles.append(v.read(names) if names else {})
        except MasterError as e:
            out.recording, out.error, out.failed_at = e.recording, str(e), e.t
        except FmiCallError as e:
            out.error = f"the co-simulation could not start: {e}"
            out.failed_at = p.t0
    out.wall_s = time.perf_counter() - start
    return out


def _wheel_beyond(name: str, n: int) -> bool:
    k = ports.indices([name], "wheel")
    return bool(k) and k[0] > n


def run(source: str | Path | Config, out_dir: str | Path | None = None, *, progress: bool | None = None,
        plots: bool = True, overwrite: bool = False):
    """Configuration (file, preset name or Config) -> results folder. Returns the
    :class:`sft_harness.results.RunFolder`; a run that fails part-way still writes
    everything it recorded and its error (and raises :class:`RunFailed`)."""
    from . import evaluate, results

    cfg = source if isinstance(source, Config) else cfgmod.load_config(source)
    folder = results.RunFolder.create(out_dir, cfg, overwrite=overwrite)
    try:
        p = plan(cfg)
    except Exception as e:
        folder.write_error(e, stage="configuration")
        raise
    folder.write_config(p.resolved())
    show = cfg.run.progress if progress is None else progress
    try:
        with results.progress_bar(p.n_steps, p.h, show, cfg.run.name) as bar:
            outcome = execute(p, progress=bar)
        summary = evaluate.summarize(outcome)
        from . import plots as plotting  # the plots read the results: results.py does not import them
        folder.write_results(outcome, summary, plot=plotting.all_plots if plots else None)
    except Exception as e:  # an unexpected failure still leaves its error in the folder
        folder.write_error(e, stage="co-simulation or results")
        raise
    if outcome.error:
        folder.write_error(RuntimeError(outcome.error), stage="co-simulation", t=outcome.failed_at)
        raise RunFailed(outcome.error, folder)
    return folder


class RunFailed(RuntimeError):
    """The co-simulation failed part-way; `folder` holds what was recorded and the error."""

    def __init__(self, message: str, folder):
        self.folder = folder
        super().__init__(f"{message} (results so far and the error are in {folder.path})")
