# Two commands on a fresh machine: `make demo` (the main job) and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin

.PHONY: demo test venv bench clean

$(BIN)/molview: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,bench]'
	touch $@

venv: $(BIN)/molview

demo: venv
	$(BIN)/molview info molecules/caffeine.xyz

test: venv
	$(BIN)/python -m pytest -q

clean:
	rm -rf $(VENV) out tests/_failures
