# hexa-check developer tasks. `make help` lists them.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.DEFAULT_GOAL := help
.PHONY: help setup demo test bench lint clean

help: ## Show this help
	@grep -E '^[a-zA-Z_-]+:.*?## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*?## "}; {printf "  make %-8s %s\n", $$1, $$2}'

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]"
	@touch $(STAMP)

setup: $(STAMP) ## Create .venv and install hexa-check with its test tools

demo: $(STAMP) ## Run hexa-check on the shipped example trajectories, write reports/
	$(BIN)/hexa-check robot show --robot hexa
	-$(BIN)/hexa-check inspect --pose 0 0 400 0 0 0 --units mm,deg
	-$(BIN)/hexa-check inspect --pose 20 -10 450 0 30 -5 --units mm,deg
	$(BIN)/hexa-check inspect --poses trajectories/poses_demo.csv --units mm,deg --json > reports/inspect_demo.json || true
	@echo "wrote reports/inspect_demo.json"

test: $(STAMP) ## Run the whole test suite
	$(BIN)/python -m pytest -q

bench: $(STAMP) ## Benchmarks: throughput against the literal per-sample form, peak memory
	$(BIN)/python benchmarks/bench_index.py

lint: $(STAMP) ## ruff and mypy
	$(BIN)/ruff check hexa_check tests benchmarks
	$(BIN)/mypy hexa_check

clean: ## Remove the environment and caches
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
	find . -name __pycache__ -prune -exec rm -rf {} +
