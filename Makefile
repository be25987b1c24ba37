# prtar — the two commands a user needs: `make demo` and `make test`.
# Each one sets up everything it needs on a fresh machine: Debian packages
# (when run as root), a virtual environment in .venv, and the package.

SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
DEMO_OUT ?= demo_out
DEB_PACKAGES := libegl1 libgl1-mesa-dri libgl1 libllvm19 glslang-tools chromium-headless-shell xvfb xdotool x11-apps
# Mitsuba's LLVM variant needs libLLVM 19; found at recipe time (after `system` may have installed it).
WITH_LLVM := export DRJIT_LIBLLVM_PATH="$${DRJIT_LIBLLVM_PATH:-$$(ls /usr/lib/x86_64-linux-gnu/libLLVM.so.19.1 /usr/lib/llvm-19/lib/libLLVM.so.19.1 /usr/lib/*/libLLVM.so.19.1 2>/dev/null | head -n 1)}";

.PHONY: demo test lint pytest system venv bench clean web upgrade

demo: venv
	$(WITH_LLVM) $(VENV)/bin/prtar demo -o $(DEMO_OUT)

test: venv lint pytest

lint: venv
	$(VENV)/bin/ruff format --check src tests benchmarks
	$(VENV)/bin/ruff check src tests benchmarks

# pytest exits 5 when it collects no test: that is a failure here, like any non-zero code.
pytest: venv
	$(WITH_LLVM) $(PY) -m pytest -n 2 -q

bench: venv
	$(WITH_LLVM) $(PY) benchmarks/run_all.py

# Missing Debian packages, installed only when we are root and apt-get exists.
system:
	@missing=""; for p in $(DEB_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing Debian packages:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	  else echo "warning: missing Debian packages:$$missing (run as root to install them)"; fi; \
	fi

venv: system web $(VENV)/.stamp-install

# The web viewer's bundle (three.js from npm + web/src, by esbuild), kept as package data so
# that pip users need no npm; rebuilt here when npm is present (the lockfile pins every
# package), else the committed bundle is used.
WEB_BUNDLE := src/prtar/web/static/prtar-viewer.js
WEB_SOURCES := $(wildcard web/src/*) web/build.mjs web/package.json web/package-lock.json

web: $(WEB_BUNDLE)

$(WEB_BUNDLE): $(WEB_SOURCES)
	@if command -v npm >/dev/null && command -v node >/dev/null; then \
	  cd web && { [ node_modules/.package-lock.json -nt package-lock.json ] || npm ci --no-audit --no-fund --loglevel=error; } && node build.mjs; \
	else echo "warning: npm not found: using the committed web viewer bundle"; fi

# The environment is the lock's, not whatever the registry serves today: lock/requirements.txt
# pins every package (all extras) with its hashes, lock/bootstrap.txt the installers themselves.
# lock/build-constraints.txt pins what source-only dependencies need to build (pymikktspace:
# a stable Cython told to regenerate the package's C, CYTHON_FORCE_REGEN=1).
LOCK := lock/requirements.txt
BOOTSTRAP := lock/bootstrap.txt
BUILD_CONSTRAINTS := lock/build-constraints.txt
PIP := $(PY) -m pip install -q --disable-pip-version-check

$(VENV)/.stamp-install: pyproject.toml $(LOCK) $(BOOTSTRAP) $(BUILD_CONSTRAINTS)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) --require-hashes -r $(BOOTSTRAP)
	CYTHON_FORCE_REGEN=1 $(PIP) --require-hashes --build-constraint $(BUILD_CONSTRAINTS) -r $(LOCK)
	$(PIP) --no-deps --no-build-isolation -e .
	$(PY) -m pip check
	touch $@

# A deliberate move to today's newest versions within pyproject.toml's ranges: re-solve both
# lock files, rebuild .venv from them, and run the tests. Commit the lock only when they pass.
UV_COMPILE = CYTHON_FORCE_REGEN=1 $(VENV)/bin/uv pip compile --quiet --upgrade --universal --fork-strategy fewest \
	--python-version 3.11 --generate-hashes --build-constraints $(BUILD_CONSTRAINTS) \
	--custom-compile-command "make upgrade"

upgrade: venv
	$(UV_COMPILE) --all-extras pyproject.toml lock/bootstrap.in -o $(LOCK)
	$(UV_COMPILE) lock/bootstrap.in -c $(LOCK) -o $(BOOTSTRAP)
	rm -rf $(VENV)
	$(MAKE) test

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache .ruff_cache web/node_modules
