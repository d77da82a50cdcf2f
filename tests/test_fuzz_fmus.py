"""A seeded mutational fuzz of fmi2DeSerializeFMUstate and of fmi2DoStep's inputs and
step sizes, on binaries/linux64/<modelIdentifier>.so of every FMU of fmu_specs.FMUS.

The fuzz runs in a subprocess (this file run as a script), so a crash of the FMU is a
failing exit code and not a dead pytest run:

    python test_fuzz_fmus.py <extracted FMU folder> <seed> <blobs> <runs>

Blobs: a genuine serialized FMU state with its payload mutated (bytes flipped, eight
bytes overwritten with NaN, an infinity, 1e300, a denormal, a small or a huge count) and
its header rebuilt, length and FNV-1a checksum right (layout: src/fmi2/src/fmu_state.rs,
parsed as in test_fmu_state.py), so only the content is wrong. Runs: a few steps, each
after setting some inputs to hostile values (NaN, infinities, 1e300, f64::MAX,
denormals), with hostile step sizes (5e-324 to 1e300, NaN, 0, negative).

Every call must return a status that is not fmi2Fatal; a refused call (any status but
fmi2OK) must have logged a message naming the function; a step that returns fmi2OK
must leave every Real output finite; no message may print a number as more than 20
digits in a row. The script prints one JSON summary line and exits 1 on the first
violation (printing it), 0 otherwise. Only the standard library, fmi2_ctypes and
fmu_specs are imported.
"""

from __future__ import annotations

import json
import math
import random
import re
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
from ctypes import byref, c_char, c_size_t, c_void_p
from pathlib import Path

HERE = Path(__file__).resolve().parent
SEED, BLOBS, RUNS = 20261218, 120, 80
TIMEOUT_S = 120

# What each FMU is run with: parameters, the inputs a base run holds, the inputs the
# fuzz may set, the base step and a long step it still takes in well under a second.
SETUPS = {
    "SftTrainCar": dict(
        reals={"speed": 60.0, "irregularity.amplitude": 0.01, "irregularity.wavelength": 30.0},
        integers={"vehicle_model": 4, "irregularity.kind": 1},
        held={**{f"wheel[{k}].z": 1e-3 for k in range(1, 5)}, **{f"wheel[{k}].vz": 1e-2 for k in range(1, 5)}},
        inputs=[f"wheel[{k}].{q}" for k in range(1, 5) for q in ("z", "vz", "y", "vy")],
        h=1e-3, long_step=10.0),
    "SftTunnel": dict(
        reals={"waves.height": 4.5, "waves.period": 12.0, "current.speed": 1.5},
        integers={"waves.type": 1, "contact[5].track": 2, "contact[6].track": 2},
        held={name: value for k in range(1, 9) for name, value in (
            (f"contact[{k}].x", 450.0 - 2.5 * (k - 1)), (f"contact[{k}].vx", 60.0),
            (f"contact[{k}].Fz", 1.5e5), (f"contact[{k}].Fy", 1e4))},
        inputs=[f"contact[{k}].{q}" for k in range(1, 33) for q in ("x", "vx", "Fz", "Fy")],
        h=1e-3, long_step=1.0),
}
WARMUP = 20
OK, FATAL = 0, 4
SPECIAL_WORDS = [struct.pack("<d", x) for x in (math.nan, math.inf, -math.inf, 1e300, -1e300, 5e-324, 0.0)] + \
    [struct.pack("<Q", n) for n in (0, 1, 7, 63, 2**40, 2**64 - 1)]
HOSTILE_VALUES = [math.nan, math.inf, -math.inf, sys.float_info.max, 1e300, -1e300, 1e20, 5e-324, -1e-310, 0.0]
HOSTILE_STEPS = [5e-324, 1e-300, 1e300, math.nan, math.inf, 0.0, -1e-3]


# ---------------------------------------------------------------------------
# The fuzz (run in the subprocess)
# ---------------------------------------------------------------------------
class Violation(Exception):
    pass


def fnv1a64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def split(blob: bytes) -> tuple[bytes, bytes]:
    """(header up to the payload length, payload)."""
    glen = struct.unpack_from("<I", blob, 16)[0]
    return blob[:20 + glen], blob[36 + glen:]


def seal(head: bytes, payload: bytes) -> bytes:
    return head + struct.pack("<QQ", len(payload), fnv1a64(payload)) + payload


def mutate(rng: random.Random, payload: bytes) -> bytes:
    p = bytearray(payload)
    for _ in range(rng.randint(1, 5)):
        i = rng.randrange(len(p))
        if rng.random() < 0.4:
            p[i] ^= rng.randint(1, 255)
        else:
            word = rng.choice(SPECIAL_WORDS)[: len(p) - i]
            p[i:i + len(word)] = word
    return bytes(p)


class Fuzz:
    def __init__(self, folder: Path):
        from fmi2_ctypes import Fmi2Library
        root = ET.parse(folder / "modelDescription.xml").getroot()
        self.name = root.find("CoSimulation").get("modelIdentifier")
        self.setup = SETUPS[self.name]
        self.vr, self.outputs = {}, []
        for sv in root.iter("ScalarVariable"):
            self.vr[sv.get("name")] = int(sv.get("valueReference"))
            if sv.get("causality") == "output" and sv[0].tag == "Real":
                self.outputs.append(sv.get("name"))
        self.L = Fmi2Library(folder / "binaries" / "linux64" / f"{self.name}.so", root.get("guid"),
                             (folder / "resources").as_uri())
        self.counts = {"blobs refused": 0, "blobs accepted": 0, "steps OK": 0, "steps refused": 0}

    # ---- checked calls -----------------------------------------------------------
    def check(self, c, name, function, status, what):
        messages = self.L.log_of(name)
        for m in messages:
            if max(map(len, re.findall(r"\d+", m)), default=0) > 20:
                raise Violation(f"{what}: a message prints a long number: {m}")
        if status == FATAL:
            raise Violation(f"{what}: {function} returned fmi2Fatal: {messages[-3:]}")
        if status != OK and not any(function in m for m in messages):
            raise Violation(f"{what}: {function} returned {status} without a message naming it: {messages[-3:]}")
        return status

    def step(self, c, name, t, h, what) -> int:
        st = self.check(c, name, "fmi2DoStep", self.L.DoStep(c, t, h, 1), what)
        if st == OK:
            vrs = [self.vr[n] for n in self.outputs]
            got, values = self.L.get_real(c, *vrs)
            bad = [(n, x) for n, x in zip(self.outputs, values) if not math.isfinite(x)]
            if got != OK or bad:
                raise Violation(f"{what}: fmi2DoStep({t!r}, {h!r}) returned fmi2OK, then fmi2GetReal {got}, "
                                f"non-finite outputs {bad[:3]}")
            self.counts["steps OK"] += 1
        else:
            self.counts["steps refused"] += 1
        return st

    def started(self, name: str):
        """A new instance, initialized with the setup's parameters and held inputs."""
        L, s = self.L, self.setup
        c = L.instantiate(name)
        assert c, L.log_of(name)
        assert L.SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
        for n, x in {**s["reals"], **s["held"]}.items():
            assert L.set_real(c, [self.vr[n]], [x]) == OK, (n, L.log_of(name))
        for n, x in s["integers"].items():
            assert L.set_integer(c, [self.vr[n]], [x]) == OK, (n, L.log_of(name))
        assert L.EnterInitializationMode(c) == OK and L.ExitInitializationMode(c) == OK, L.log_of(name)
        return c

    def blob(self, c) -> bytes:
        L, s, n = self.L, c_void_p(), c_size_t()
        assert L.GetFMUstate(c, byref(s)) == OK and L.SerializedFMUstateSize(c, s, byref(n)) == OK
        buf = (c_char * n.value)()
        assert L.SerializeFMUstate(c, s, buf, n.value) == OK
        L.FreeFMUstate(c, byref(s))
        return bytes(buf)

    # ---- the two fuzzes ----------------------------------------------------------
    def blobs(self, rng: random.Random, count: int):
        h = self.setup["h"]
        base = self.started("base")
        for i in range(WARMUP):
            assert self.L.DoStep(base, i * h, h, 1) == OK
        head, payload = split(self.blob(base))
        self.L.FreeInstance(base)
        for k in range(count):
            name = f"blob{k}"
            print(f"BEGIN {name}", file=sys.stderr, flush=True)
            bad = seal(head, mutate(rng, payload))
            c = self.started(name)
            s = c_void_p()
            st = self.check(c, name, "fmi2DeSerializeFMUstate",
                            self.L.DeSerializeFMUstate(c, (c_char * len(bad)).from_buffer_copy(bad), len(bad), byref(s)),
                            f"mutated blob {k}")
            if st == OK:
                self.counts["blobs accepted"] += 1
                self.check(c, name, "fmi2SetFMUstate", self.L.SetFMUstate(c, s), f"mutated blob {k}")
                self.step(c, name, WARMUP * h, h, f"the step after mutated blob {k}")
                self.L.FreeFMUstate(c, byref(s))
            else:
                self.counts["blobs refused"] += 1
            self.L.FreeInstance(c)

    def runs(self, rng: random.Random, count: int):
        for k in range(count):
            name = f"run{k}"
            print(f"BEGIN {name}", file=sys.stderr, flush=True)
            c = self.started(name)
            self.run(rng, c, name, f"run {k}")
            self.L.FreeInstance(c)

    def run(self, rng: random.Random, c, name: str, what: str):
        """A few steps, each after setting a few inputs, until a call is refused."""
        inputs, long_step, t = self.setup["inputs"], self.setup["long_step"], 0.0
        for j in range(rng.randint(1, 3)):
            for _ in range(rng.randint(0, 3)):
                n = rng.choice(inputs)
                x = rng.choice(HOSTILE_VALUES) if rng.random() < 0.6 else rng.uniform(-1e4, 1e4)
                st = self.check(c, name, "fmi2SetReal", self.L.set_real(c, [self.vr[n]], [x]), f"{what}: {n} = {x!r}")
                if (st == OK) != math.isfinite(x):
                    raise Violation(f"{what}: fmi2SetReal({n} = {x!r}) returned {st}")
                if st != OK:
                    return
            h = rng.choice(HOSTILE_STEPS + [long_step]) if rng.random() < 0.5 else rng.uniform(1e-4, 0.05)
            if self.step(c, name, t, h, f"{what}, step {j}") != OK:
                return
            t += h


def main(folder: str, seed: int, blobs: int, runs: int) -> int:
    sys.path.insert(0, str(HERE))
    fuzz = Fuzz(Path(folder))
    rng = random.Random(seed)
    try:
        fuzz.blobs(rng, blobs)
        fuzz.runs(rng, runs)
    except Violation as v:
        print(json.dumps({"fmu": fuzz.name, "violation": str(v), **fuzz.counts}))
        return 1
    print(json.dumps({"fmu": fuzz.name, "violation": None, **fuzz.counts}))
    return 0


# ---------------------------------------------------------------------------
# The test (in pytest)
# ---------------------------------------------------------------------------
def test_fuzzed_states_and_steps_never_crash_never_fatal_never_ok_with_non_finite_outputs(extracted_fmu, fmu):
    p = subprocess.run([sys.executable, __file__, str(extracted_fmu), str(SEED), str(BLOBS), str(RUNS)],
                       cwd=HERE, capture_output=True, text=True, timeout=TIMEOUT_S)
    begun = [line[6:] for line in p.stderr.splitlines() if line.startswith("BEGIN ")]
    assert p.returncode in (0, 1), (f"the fuzz subprocess exited with {p.returncode} (a crash of the FMU) during "
                                    f"{begun[-1] if begun else 'set-up'}:\n{p.stderr[-3000:]}")
    summary = json.loads(p.stdout.strip().splitlines()[-1])
    print(f"\nfuzz of {fmu.name} (seed {SEED}): {summary}")
    assert summary["violation"] is None, summary["violation"]
    assert summary["blobs refused"] + summary["blobs accepted"] == BLOBS
    assert summary["blobs refused"] > 0 and summary["blobs accepted"] > 0 and summary["steps OK"] > 0, summary


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])))
