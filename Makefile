# cotmon developer entry points. `make demo` and `make test` work on a fresh machine with Python 3.11.
PYTHON ?= python3.11
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint fmt bench clean install

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "need $(PYTHON) on PATH (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[dev,llm,serve,browser]'
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/cotmon demo --out demo-out

test: $(STAMP)
	@if [ "$$(id -u)" -eq 0 ]; then scripts/install_browser.sh || echo "chromium not installed; browser tests will be skipped"; fi
	$(BIN)/ruff check src tests
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check src tests
	$(BIN)/ruff format --check src tests

fmt: $(STAMP)
	$(BIN)/ruff check --fix src tests
	$(BIN)/ruff format src tests

DATASET ?= ../shared/drivealignbench/dev
bench: $(STAMP)
	$(BIN)/cotmon bench $(DATASET)

clean:
	rm -rf $(VENV) demo-out .pytest_cache build *.egg-info src/*.egg-info

# A real local OpenAI-compatible judge (Gemma 3 270M GGUF on llama-cpp-python, loopback :8080). The first
# run builds llama.cpp portable (~2-4 min; the wheel is kept in ~/.cache/cotmon/wheels), later runs take seconds.
# Then: COTMON_LOCAL_JUDGE_URL=http://127.0.0.1:8080/v1 cotmon eval DATASET --monitor f-llm --judge local
.PHONY: local-judge local-judge-stop
local-judge: $(STAMP)
	VENV=$(abspath $(VENV)) scripts/local_judge.sh start

local-judge-stop:
	scripts/local_judge.sh stop
