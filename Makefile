# discon_py: `make demo` runs the paper's study, `make study-all` the same study on the three shipped
# turbines, `make test` runs the tests, `make docs` builds the documentation into docs/_build/html.
# Both create the virtual environment .venv on first use (Debian + Python 3.11).
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: venv lib test demo study-all bench docs plants controllers clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test,mpi,openfast,docs]'
	$(BIN)/python -m pip install -q --no-deps rosco==2.10.6
	touch $(STAMP)

venv: $(STAMP)

lib: $(STAMP)
	$(BIN)/discon-py build

# two workers (pytest-xdist), each test file kept on one (its module fixtures are built once)
TEST_WORKERS ?= 2
# the IEA 22 MW semi-submersible's v4 model (tests/data/iea22: the files it names, Apache-2.0)
export DISCON_PY_IEA22_REPO ?= $(CURDIR)/tests/data/iea22
test: lib
	$(BIN)/python -m pytest -q -n $(TEST_WORKERS) --dist loadfile

demo: lib
	$(BIN)/discon-py study params/usflowt.yaml -o reports/usflowt

# each turbine on its own wind speeds; reports/all/report.md has the cross-turbine verdicts
TURBINES := params/usflowt.yaml params/iea15mw_volturnus.yaml params/nrel5mw_oc3.yaml
study-all: lib
	$(BIN)/discon-py study $(TURBINES) -o reports/all

# the floating plants, from their OpenFAST models alone (discon-py identify; OpenFAST from $$OPENFAST or PATH):
# params/identified/*.yaml, the IEA 15 MW merged into its shipped controller file, the IEA 22 MW with its own
# ROSCO DISCON.IN converted (its v4 deck upgraded from $$DISCON_PY_IEA22_REPO, default tests/data/iea22)
plants: lib
	$(BIN)/discon-py identify "$$($(BIN)/python -c 'from discon_py.openfast import rosco_files; print(rosco_files.umaine_semi_model())')" \
	  --merge params/iea15mw_volturnus.yaml -o params/identified/iea15mw_volturnus.yaml --data-dir params/identified/data
	$(BIN)/discon-py identify "$$($(BIN)/python -c 'from discon_py.openfast.iea22 import iea22_semi_model; print(iea22_semi_model("build/iea22"))')" \
	  -o params/identified/iea22mw_semi.yaml --data-dir params/identified/data

# the floating controllers (params/designed/): the plant identified from the OpenFAST model alone (its runs reused
# from the result cache); for the IEA 15 MW a design per compensation mode (discon-py init on the built-in
# simulator, params/designed/candidates/) and the pitch design with its compensation ramp from 1.0 and 1.1 times
# rated (discon-py vary: rated and the variable's upper bound), all four and the model's ROSCO flown in OpenFAST on
# the training seed 3001 (discon-py dlc), and the lowest design objective there kept (discon-py select)
IEA15_MODEL = $$($(BIN)/python -c 'from discon_py.openfast import rosco_files; print(rosco_files.umaine_semi_model())')
IEA22_MODEL = $$($(BIN)/python -c 'from discon_py.openfast.iea22 import iea22_semi_model; print(iea22_semi_model("build/iea22"))')
IEA15_PLANT = params/designed/iea15mw_volturnus.plant.yaml
IEA15 = params/designed/candidates/iea15mw_volturnus
IEA15_CANDIDATES = $(IEA15)_pitch.yaml $(IEA15)_dual.yaml $(IEA15)_pitch_ramp10.yaml $(IEA15)_pitch_ramp11.yaml
controllers: lib
	$(BIN)/discon-py identify "$(IEA15_MODEL)" -o $(IEA15_PLANT) --data-dir params/designed/data
	$(BIN)/discon-py init "$(IEA15_MODEL)" --plant $(IEA15_PLANT) --compensation pitch -o $(IEA15)_pitch.yaml
	$(BIN)/discon-py init "$(IEA15_MODEL)" --plant $(IEA15_PLANT) --compensation dual -o $(IEA15)_dual.yaml
	$(BIN)/discon-py vary $(IEA15)_pitch.yaml ramp_start_ratio=1.0 -o $(IEA15)_pitch_ramp10.yaml
	$(BIN)/discon-py vary $(IEA15)_pitch.yaml ramp_start_ratio=1.1 -o $(IEA15)_pitch_ramp11.yaml
	$(BIN)/discon-py dlc "$(IEA15_MODEL)" $(IEA15_CANDIDATES) --rosco --speeds 4:24:2 --seeds 3001 --tmax 400 \
		--transient 100 --initial-conditions params/iea15mw_volturnus.yaml -o build/select/iea15mw_volturnus
	$(BIN)/discon-py select build/select/iea15mw_volturnus/dlc.json -o params/designed/iea15mw_volturnus.yaml
	$(BIN)/discon-py init "$(IEA22_MODEL)" -o params/designed/iea22mw_semi.yaml --data-dir params/designed/data

bench: lib
	$(BIN)/python bench/bench_law.py

# the documentation site: docs/conf.py regenerates the reference pages (docs/parameters.md among them)
# from the code first; -W -n: a warning or a broken internal reference fails the build
docs: $(STAMP)
	$(BIN)/discon-py docs -o docs/parameters.md
	$(BIN)/python -m sphinx -W --keep-going -n -q -b html docs docs/_build/html

clean:
	rm -rf $(VENV) build src/*.egg-info src/discon_py/lib reports docs/_build
