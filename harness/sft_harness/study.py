"""The study modules under one name, and ``python -m sft_harness.study`` (= ``sft study``).

A study is split into its definition (:mod:`sft_harness.study_definition`: the study
TOML read into its cases), one case (:mod:`sft_harness.study_case`: its fingerprint and
running it into its folder), the runner (:mod:`sft_harness.study_runner`, with the local
process pool and the dask backend :mod:`sft_harness.cluster`) and the summaries
(:mod:`sft_harness.study_summary`: key figures, ``study.md``). The command line is
``sft study`` in :mod:`sft_harness.cli`.

This module gathers their public names for scripts written against the single module it
once was. It sits at the command line's level: the report, the sections and the runner
import the modules above, never this one.
"""

from __future__ import annotations

import sys

from .study_case import fingerprint, normalised, run_case, same_configuration  # noqa: F401
from .study_definition import (DEFAULT_STUDY, STUDY_DIR, Axis, Case, Study, StudyError, list_studies,  # noqa: F401
                               load_study, parse_path, parse_study, reduced, set_path, study_path)
from .study_runner import StudyResult, planned, run_study  # noqa: F401
from .study_summary import (FIGURES_VERSION, THESIS_SPERLING_FACTOR, _f, _read_json, case_figures,  # noqa: F401
                            check_group, finished_ok, first_car, load_channels, profile_figures, summary_markdown,
                            summary_rows)


def main(argv: list[str] | None = None) -> int:
    """``python -m sft_harness.study ARGS`` is ``sft study ARGS``."""
    from .cli import main as cli_main

    return cli_main(["study", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
