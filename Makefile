# Two commands on a fresh machine: `make demo` (the main job) and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin

.PHONY: demo test venv bench clean

$(BIN)/molview: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,bench,editor,batch]'
	touch $@

venv: $(BIN)/molview

# The main job: caffeine in the education style, in a window where there is a
# display, otherwise rendered headless to out/caffeine-education.png.
demo: venv
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(BIN)/molview --style stylesheets/education.json molecules/caffeine.xyz; \
	else \
	  mkdir -p out && $(BIN)/molview render --style stylesheets/education.json \
	    molecules/caffeine.xyz -o out/caffeine-education.png; \
	fi

test: venv
	$(BIN)/python -m pytest -q

# FPS per style x molecule relative to `default` (docs/benchmark.md); `make bench ARGS=--quick`
bench: venv
	$(BIN)/molview bench $(ARGS)

clean:
	rm -rf $(VENV) out tests/_failures
