PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv run test bench clean browser

# Debian's chromium for the report's browser tests (tests/test_report.py); skipped when present
CHROMIUM := /usr/bin/chromium

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,engines]'
	touch $(STAMP)

venv: $(STAMP)

run: $(STAMP)
	$(BIN)/wingalign simulate --out out/paper-2009 --report

browser:
	@if [ -x $(CHROMIUM) ]; then :; \
	elif [ "$$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then \
	  echo "note: $(CHROMIUM) is missing and cannot be installed here (needs root and apt-get): the browser tests skip (they fail when CI is set)"; \
	else \
	  echo "installing Debian's chromium for the browser tests"; \
	  for i in 1 2 3; do \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null && break; \
	    echo "apt-get failed (try $$i of 3)"; sleep 10; \
	  done; \
	fi

test: $(STAMP) browser
	$(BIN)/python -m pytest

bench: $(STAMP)
	@set -e; for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f; done

clean:
	rm -rf $(VENV) out
