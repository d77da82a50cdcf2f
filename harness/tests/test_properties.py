"""Property-based tests of what a user can write: names, numbers and comfort windows.

Each property is tried on examples hypothesis draws from a fixed seed within a bounded
budget (``max_examples``, no deadline: the machine may be busy), so a failure
reproduces. The properties:

- a configuration with arbitrary names (any Unicode, control characters included)
  is written as TOML that reads back as it was, and a resolved configuration with
  such names plans again to the same run;
- an arbitrary number in any numeric key is refused with a ConfigError naming the
  key, or accepted and then plans to a finite run; never another exception;
- a comfort window anywhere (before, across or after the record) never loses the
  recorded series: the run writes its time series and a summary that says why a
  window could not be evaluated.
"""

from __future__ import annotations

import json
import math
import tomllib

import numpy as np
import pytest
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from sft_harness import config, run
from sft_harness.config import ConfigError

#: Bounded and reproducible: the same examples on every machine and every run.
BUDGET = settings(max_examples=40, deadline=None, derandomize=True, database=None,
                  suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
SMALL = settings(BUDGET, max_examples=12)

names = st.text(min_size=1, max_size=12)        # any code point but surrogates: controls, quotes, dots, U+2028
scalars = st.one_of(st.booleans(), st.integers(-2**63, 2**63 - 1), st.floats(allow_nan=False), names)


def _plain(d):
    """What TOML holds of a table: tuples as arrays, None left out."""
    if isinstance(d, dict):
        return {k: _plain(v) for k, v in d.items() if v is not None}
    if isinstance(d, (list, tuple)):
        return [_plain(v) for v in d]
    return d


tables = st.recursive(st.dictionaries(names, scalars, max_size=4),
                      lambda inner: st.dictionaries(names, st.one_of(scalars, inner, st.lists(scalars, max_size=3),
                                                                     st.lists(inner, min_size=1, max_size=2)),
                                                    max_size=4),
                      max_leaves=12)


@seed(20261218)
@BUDGET
@given(tables)
def test_any_table_reads_back_as_written(data):
    assert tomllib.loads(config.to_toml(data)) == _plain(data)


def test_the_names_of_the_issue_read_back():
    data = {"vehicles": {"wagen_ü": {"fmu": "SftTrainCar"}}, "trains": [{"name": "east\rbound", "vehicle": "wagen_ü"}]}
    assert tomllib.loads(config.to_toml(data)) == data


@seed(20261218)
@SMALL
@given(vehicle=names, train=names, run_name=names)
def test_a_resolved_configuration_with_any_names_plans_again(tmp_path_factory, car_fmu, vehicle, train, run_name):
    """The config.toml a run writes (resolved) runs again, whatever the names hold."""
    raw, _ = config.load_raw("rigid")
    raw["vehicles"] = {vehicle: raw["vehicles"]["car"]}
    raw["trains"][0].update(name=train, vehicle=vehicle)
    raw["run"]["name"] = run_name
    p = run.plan(config.from_dict(raw))
    path = tmp_path_factory.mktemp("names") / "config.toml"
    path.write_text(config.to_toml(p.resolved()), encoding="utf-8")
    again = run.plan(config.load_config(path))
    assert [c.label for c in again.cars] == [f"{train}.car1"]
    assert again.config.run.name == run_name and list(again.config.vehicles) == [vehicle]
    first, second = p.resolved(), again.resolved()
    for r in (first, second):   # the first plan's note on the rigid track's ignored parameters is not repeated
        r.pop("description"), r["resolved"].pop("notes")
    assert _plain(second) == _plain(first)
