# The two commands of the README, and a few more. Each works on a fresh clone:
# the first run creates .venv and installs triune into it.
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-dev
EXTRAS ?= dev,baselines
JOBS ?= 2
TEST_JOBS ?= auto

.PHONY: demo reproduce test pytest kernels lint docs docs-check package compiled pytest-compiled bench clean

$(STAMP): pyproject.toml
	@echo "Installing triune with the extras $(EXTRAS) into $(VENV) (a few minutes the first time):"
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --disable-pip-version-check --progress-bar off -e '.[$(EXTRAS)]' \
		| { grep --line-buffered -E '^(Collecting|Processing|Installing|Successfully)' || true; }
	touch $@

## The main job: regenerate every registered result of the thesis into report/, each
## experiment's seeds spread over $(JOBS) processes.
reproduce: $(STAMP)
	$(BIN)/triune reproduce --jobs $(JOBS)

## Run the demo mind and print its trace.
demo: $(STAMP)
	$(BIN)/triune demo

## The whole test suite: lint, formatting, types, import contracts, the docs build, the
## package and the compiled runtime's wheel side by side (while GLAS's compiled kernels fill
## their cache), then the tests over $(TEST_JOBS) processes, with the machine to themselves,
## and the runtime's tests again against the compiled wheel; any failure fails it.
test: $(STAMP)
	$(MAKE) --no-print-directory --output-sync=line -j4 lint docs-check package kernels compiled
	$(MAKE) --no-print-directory pytest pytest-compiled

pytest: $(STAMP)
	$(BIN)/python -m pytest -n $(TEST_JOBS) --durations=15

kernels: $(STAMP)
	$(BIN)/python -c 'from tests._compiled import compile_kernels; compile_kernels()'

## Build the sdist and, from it, the wheel; install the wheel alone (numpy is its only
## dependency) in a clean environment and check every command there: what needs no extra
## runs, what needs one says which.
package: $(STAMP)
	rm -rf dist-check .venv-numpy-only
	$(BIN)/python -m build --outdir dist-check . >/dev/null
	$(PYTHON) -m venv .venv-numpy-only
	.venv-numpy-only/bin/python -m pip install --quiet --disable-pip-version-check dist-check/*.whl
	.venv-numpy-only/bin/python .ci/numpy_only.py .venv-numpy-only/bin/triune

## The optional compiled runtime (mypyc), built as a wheel from a copy of the tree (mypyc
## compiles in place) and unpacked into .build-compiled/site.
COMPILED := .build-compiled
compiled: $(COMPILED)/.built

$(COMPILED)/.built: $(STAMP) pyproject.toml $(shell find src -name '*.py')
	rm -rf $(COMPILED) && mkdir -p $(COMPILED)/tree
	cp -r pyproject.toml README.md src $(COMPILED)/tree/
	cd $(COMPILED)/tree && HATCH_BUILD_HOOK_ENABLE_MYPYC=1 ../../$(BIN)/python -m build --wheel \
		--no-isolation --outdir .. . >/dev/null
	$(BIN)/python -m zipfile -e $(COMPILED)/triune-*.whl $(COMPILED)/site
	touch $@

## The runtime's tests against the compiled wheel: both builds keep one behavior.
pytest-compiled: $(COMPILED)/.built
	PYTHONPATH=$(COMPILED)/site $(BIN)/python .ci/compiled.py
	PYTHONPATH=$(COMPILED)/site $(BIN)/python -m pytest -n $(TEST_JOBS) -p no:cacheprovider -q tests/core

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/lint-imports
	$(BIN)/python .ci/shape.py --summary --check

## The documentation site builds with no warning.
docs-check: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet --site-dir .site-check

## The documentation site (the guide and the API reference from the docstrings), served locally.
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs serve

## Benchmarks, in their own environment (it also holds cst-python, for comparison).
bench:
	$(PYTHON) -m venv .venv-bench
	.venv-bench/bin/python -m pip install --quiet --disable-pip-version-check -e . -r benchmarks/requirements.txt
	.venv-bench/bin/python -m pip install --quiet --disable-pip-version-check -e '.[plot,yaml,gym,baselines,redis,web,fast,dask]' 'playwright>=1.40'
	.venv-bench/bin/python benchmarks/core_throughput.py
	.venv-bench/bin/python benchmarks/bn_scaling.py
	.venv-bench/bin/python benchmarks/glas_learning.py
	.venv-bench/bin/python benchmarks/glas_evaluation.py
	.venv-bench/bin/python benchmarks/glas_online.py
	.venv-bench/bin/python benchmarks/store_sharing.py
	.venv-bench/bin/python benchmarks/sweep_spread.py
	.venv-bench/bin/python benchmarks/trace_store.py
	.venv-bench/bin/python benchmarks/inspector_overhead.py

clean:
	rm -rf $(VENV) .venv-bench .mypy_cache .ruff_cache .pytest_cache .hypothesis report
