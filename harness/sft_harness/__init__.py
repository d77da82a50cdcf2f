"""Co-simulation harness for the submerged floating tunnel (SFT) FMUs.

Modules:

- :mod:`sft_harness.fmu` -- opening FMUs with fmpy, freeing every instance, and
  FMI errors that carry the function, the status and the FMU's own messages;
- :mod:`sft_harness.ports` -- the port contract of interface.md as typed port groups,
  and the checks of vehicle and tunnel FMUs against it;
- :mod:`sft_harness.config`, :mod:`sft_harness.presets` -- TOML configurations, checked
  against the FMUs' modelDescriptions, and the shipped presets;
- :mod:`sft_harness.master` -- the co-simulation master (counted steps, Jacobi and
  Gauss-Seidel, one get and one set per FMU per step);
- :mod:`sft_harness.standins` -- the rigid-track stand-in for the tunnel;
- :mod:`sft_harness.run` -- one run from a configuration to a results folder;
- :mod:`sft_harness.evaluate` -- comfort, serviceability and independent checks;
- :mod:`sft_harness.results`, :mod:`sft_harness.plots` -- the results folder and its plots;
- :mod:`sft_harness.study_definition`, :mod:`sft_harness.study_case`,
  :mod:`sft_harness.study_runner` (with :mod:`sft_harness.cluster`),
  :mod:`sft_harness.study_summary` -- studies: their definition, one case, running many
  in parallel (resumable), their key figures; :mod:`sft_harness.report` their
  Markdown/HTML reports;
- :mod:`sft_harness.comfort` -- Sperling, motion sickness and EN 12299 metrics;
- :mod:`sft_harness.rigid_track` -- the train car over a rigid track;
- :mod:`sft_harness.packaging` -- building and packaging the FMUs;
- :mod:`sft_harness.cli` -- the ``sft`` command.
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
