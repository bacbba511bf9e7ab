# vehdyn: the two commands of the README's Quickstart do all set-up.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP_RUN := $(VENV)/.installed-run
STAMP_DEV := $(VENV)/.installed-dev
DEMO_OUT ?= vehdyn-demo

.PHONY: demo test lint format bench typecheck docs fuzz clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP_RUN): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(STAMP_DEV): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $@ $(STAMP_RUN)

demo: $(STAMP_RUN)
	$(BIN)/vehdyn demo --out $(DEMO_OUT) --overwrite

test: $(STAMP_DEV)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/python -m pytest -q -n auto

lint: $(STAMP_DEV)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: $(STAMP_DEV)
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

# mypy (from the dev extra) with the project config of pyproject.toml; incremental through its
# cache (.mypy_cache: a full check ~1 min on 2 cores, a re-check of unchanged files seconds)
typecheck: $(STAMP_DEV)
	$(BIN)/mypy

docs: $(STAMP_DEV)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict

# bad-input fuzz suite, long profile (>= 10 000 cases; result recorded in docs/fuzz.md)
fuzz: $(STAMP_DEV)
	$(BIN)/python -m tests.fuzz.profile 10000 --write docs/fuzz.md

bench: $(STAMP_DEV)
	$(BIN)/python benchmarks/run.py

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache .ruff_cache .mypy_cache site
