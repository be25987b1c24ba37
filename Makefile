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

.PHONY: demo test lint pytest system venv bench clean web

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

# build-constraints.txt pins what source-only dependencies need to build (pymikktspace: Cython)
$(VENV)/.stamp-install: pyproject.toml build-constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q --build-constraint build-constraints.txt -e ".[dev,reference,bench,cluster,normalmaps]"
	touch $@

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache .ruff_cache web/node_modules
