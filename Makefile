# hexa-check developer tasks. `make help` lists them.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
FUZZ_SECONDS ?= 300

.DEFAULT_GOAL := help
.PHONY: help setup browser demo test bench lint fuzz mutation clean

help: ## Show this help
	@grep -E '^[a-zA-Z_-]+:.*?## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*?## "}; {printf "  make %-8s %s\n", $$1, $$2}'

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]"
	@$(BIN)/python -m compileall -q hexa_check >/dev/null  # byte-code once: the shell may forbid writing it at import
	@touch $(STAMP)

setup: $(STAMP) browser ## Create .venv, install hexa-check with its test tools, and Chromium for the HTML tests

browser: ## Install Debian's Chromium when it is missing (the HTML report tests drive it)
	@command -v chromium >/dev/null || (apt-get update -qq && apt-get install -y -qq chromium >/dev/null) \
	 || echo "warning: could not install chromium (not root?); the browser tests will be skipped" >&2

demo: $(STAMP) ## Validate the shipped example trajectories, simulate one in MuJoCo; reports in reports/
	$(BIN)/hexa-check robot show --robot hexa
	@$(BIN)/hexa-check inspect --pose 0 0 410 20 20 0 --units mm,deg; echo "  -> exit $$? (1: this pose is below the stop threshold)"
	@$(BIN)/hexa-check validate trajectories/*.yaml --propose reports/proposals --html reports; \
	 echo "  -> exit $$? (1: findings; the examples are unsafe on purpose but pick_place_safe, circle_safe, hexapod_safe and linear_hexa_safe)"
	@$(BIN)/hexa-check simulate trajectories/fig3_escape.yaml --backend mujoco --html reports/mujoco; \
	 echo "  -> exit $$? (1: the supervisor trips; physics figures above, page in reports/mujoco/)"
	@$(BIN)/hexa-check validate trajectories/*.yaml --format json -o reports/validate.json; \
	 $(BIN)/hexa-check validate trajectories/*.yaml --format junit -o reports/validate.junit.xml; \
	 echo "reports written: reports/index.html (open it in a browser), reports/validate.json, reports/validate.junit.xml, reports/proposals/"; \
	 echo "next: source $(VENV)/bin/activate (or call $(BIN)/hexa-check) to run the README's hexa-check commands"

test: $(STAMP) browser ## Run the whole test suite
	NUMPY_MADVISE_HUGEPAGE=0 $(BIN)/python -m pytest -q -n auto  # one worker per core (pytest-xdist); small pages as the command line (hexa_check/heap.py)

bench: $(STAMP) ## Benchmarks: index against the literal per-sample form, 10-minute validation, MuJoCo backend
	@$(BIN)/python -m compileall -q hexa_check >/dev/null
	$(BIN)/python benchmarks/bench_index.py
	$(BIN)/python benchmarks/bench_validate.py
	$(BIN)/python benchmarks/bench_mujoco.py

fuzz: $(STAMP) ## Fuzz the trajectory, robot and joint-log loaders for FUZZ_SECONDS (default 300)
	$(BIN)/python fuzz/fuzz_loaders.py $(FUZZ_SECONDS)

mutation: $(STAMP) ## Mutation testing (mutmut 2, scratch copy) of index, braking, findings, runs, gate
	@$(BIN)/python -c "import mutmut" 2>/dev/null || $(BIN)/python -m pip install --quiet -e ".[mutation]"
	$(BIN)/python tools/mutation/run.py

lint: $(STAMP) ## ruff and mypy
	$(BIN)/ruff check hexa_check tests benchmarks
	$(BIN)/mypy hexa_check

clean: ## Remove the environment and caches
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
	find . -name __pycache__ -prune -exec rm -rf {} +
