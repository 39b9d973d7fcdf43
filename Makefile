# truespline: `make demo` builds everything and writes the report;
# `make test` builds everything and runs every test (Rust and Python).
# Needs Rust (cargo), Python >= 3.9 with venv, and a C compiler.

# rustup installs cargo here; CI's environment may not have it on PATH.
export PATH := $(HOME)/.cargo/bin:$(PATH)

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(VENV)/bin/pip
STAMP  := $(VENV)/.deps-stamp
BUILT  := $(VENV)/.built-stamp
SOURCES := $(shell find crates python -name '*.rs' -o -name '*.py' -o -name 'Cargo.toml' 2>/dev/null) Cargo.toml pyproject.toml

.PHONY: all build wheel demo test test-full test-rust test-python chromium inkscape screenshots bench lint docs clean libspiro fuzz

all: build

# The dependencies and every extra of pyproject.toml (the one list of versions).
$(STAMP): pyproject.toml tools/requirements.py
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PY) -c "import tomllib" 2>/dev/null || $(PIP) install --quiet tomli
	$(PY) tools/requirements.py > $(VENV)/requirements.txt
	$(PIP) install --quiet "maturin>=1.5,<2" -r $(VENV)/requirements.txt
	touch $@

$(BUILT): $(STAMP) $(SOURCES)
	$(VENV)/bin/maturin develop --release --quiet
	touch $@

build: $(BUILT)

# A wheel to install elsewhere: dist/truespline-*.whl (abi3, CPython >= 3.9).
wheel: $(STAMP)
	$(VENV)/bin/maturin build --release --quiet --out dist

demo: build libspiro
	mkdir -p build
	$(VENV)/bin/truespline curve --sigma 0 --kappa0 0 --dkappa0 1 --length 4 --svg build/demo-curve.svg
	$(VENV)/bin/truespline spline --points "0,0 1,1 2,0 3,1 4,0" --scale-invariant --svg build/demo-spline.svg
	$(VENV)/bin/truespline reproduce --out build/report
	@echo "Open build/report/index.html to see the report."

# Profile `quick` (Cargo.toml): release optimisation without LTO, which
# compiles the tests of a fresh clone in a third of the time.
test-rust:
	cargo test --workspace --exclude truespline-python --profile quick
	cargo test -p truespline-output --features kurbo --profile quick

# The editor's browser test drives Debian's Chromium through Playwright.
chromium:
	@command -v chromium >/dev/null 2>&1 || { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium; }

# The spline's energy is compared with libspiro, Debian's libspiro1.
libspiro:
	@ldconfig -p | grep -q libspiro.so.1 || { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q libspiro1; }

# The Inkscape effects are tested in Debian's inkscape, whose GUI (needed
# for extension actions in Inkscape 1.2) runs under a virtual X display.
inkscape:
	@command -v inkscape >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1 || { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends inkscape xvfb xauth; }

test-python: build chromium libspiro inkscape
	$(PY) -m pytest -q

test: test-rust test-python

# The long tier: every test, then the campaigns again at full size
# (TRUESPLINE_FULL=1: the tests marked campaign, and the Rust campaigns).
test-full: test
	TRUESPLINE_FULL=1 cargo test --profile quick -p truespline-solvers --test completeness --test fixed_length
	TRUESPLINE_FULL=1 cargo test --profile quick -p truespline-output --test offset_campaign
	TRUESPLINE_FULL=1 $(PY) -m pytest -q -m campaign

# The nightly robustness campaign: 10^5 examples per public
# Python function (hypothesis) and per solver entry point (proptest).
# `make test` runs the same properties at a short size.
fuzz: build
	TRUESPLINE_FUZZ=nightly $(PY) -m pytest -q tests/test_fuzz.py
	PROPTEST_CASES=100000 cargo test --profile quick -p truespline-solvers --test no_panic

# Formatting, lints, the type check and the stubs against the compiled module.
lint: build
	cargo fmt --all --check
	cargo clippy --workspace --all-targets --release -- -D warnings
	cargo clippy -p truespline-output --features kurbo --all-targets --release -- -D warnings
	$(VENV)/bin/ruff check python tests bench
	$(VENV)/bin/ruff format --check python tests bench
	$(PY) -m mypy
	$(PY) -m mypy.stubtest truespline._core

# The API reference: Sphinx over the docstrings (a broken one fails the
# build) and rustdoc of the crates, both with warnings as errors. The
# bindings crate is left out of rustdoc (it documents the Python surface,
# which Sphinx covers; rustdoc also fails inside the numpy crate there).
docs: build
	$(VENV)/bin/sphinx-build -q -W --keep-going -b html docs/api build/docs
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --release --exclude truespline-python
	@echo "API reference: build/docs/index.html"

# The pictures of docs/inkscape.md and docs/fonts.md, made by the tests that check them.
screenshots: build inkscape
	$(PY) -m pytest -q tests/test_inkscape.py tests/test_fonts.py -k "applies_the_spline or fontmake"
	cp build/screenshots/inkscape-nodes.png build/screenshots/inkscape-spline.png build/screenshots/font-glyphs.png docs/images/

# Every table of docs/benchmarks.md, regenerated (bench/report.py runs them all).
bench: build libspiro
	$(PIP) install --quiet pyclothoids
	$(PY) bench/report.py

clean:
	rm -rf $(VENV) build target dist
