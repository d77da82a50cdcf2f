# The two commands of the README:
#   make run    builds both FMUs, sets up the Python environment, runs the main job
#   make test   builds, sets up, and runs every Rust and Python test
# Everything they need is installed from crates.io and PyPI into this folder.

PYTHON ?= python3.11
VENV   := .venv
PY     := $(VENV)/bin/python
CARGO  ?= cargo

.PHONY: run test fmus venv rust-test py-test bench studies clean help

help:
	@echo "make run    build the FMUs and run the main job"
	@echo "make test   run every Rust and Python test"
	@echo "make fmus   build release binaries and write dist/*.fmu"
	@echo "make bench  print the speed benchmarks"
	@echo "make studies  every study of the thesis and beyond, then results/report.html"

$(VENV)/.installed: harness/pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e 'harness[test]'
	touch $@

venv: $(VENV)/.installed

fmus:
	python3 harness/sft_harness/packaging.py

# The main job: the default study (Table 6.1's load cases at 50 and 100 m/s) and its
# report; rerunning resumes (finished cases are kept).
run: fmus venv
	$(PY) -m sft_harness study run load_cases

# Every study of the thesis (Chapters 6-7) and beyond, resumable, then the suite report.
studies: fmus venv
	$(PY) -m sft_harness study run all

rust-test:
	$(CARGO) test --workspace --quiet
	$(CARGO) clippy --workspace --all-targets -- -D warnings

py-test: fmus venv
	$(PY) -m pytest -q harness/tests tests

test: rust-test py-test

bench: fmus venv
	$(CARGO) run --release -p sft-tunnel --example bench_tunnel

clean:
	rm -rf dist target $(VENV)
