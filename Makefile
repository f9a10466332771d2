# discon_py: `make demo` runs the paper's study, `make test` runs the tests.
# Both create the virtual environment .venv on first use (Debian + Python 3.11).
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: venv lib test demo bench docs clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test,mpi,openfast]'
	$(BIN)/python -m pip install -q --no-deps rosco==2.10.6
	touch $(STAMP)

venv: $(STAMP)

lib: $(STAMP)
	$(BIN)/discon-py build

test: lib
	$(BIN)/python -m pytest -q

demo: lib
	$(BIN)/discon-py study params/usflowt.yaml -o reports/usflowt

bench: lib
	$(BIN)/python bench/bench_law.py

docs: $(STAMP)
	$(BIN)/discon-py docs -o docs/parameters.md

clean:
	rm -rf $(VENV) build src/*.egg-info src/discon_py/lib reports
