PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# the runtime environment of `make run`: the tested versions of the lock file, no test or engine extras
RUN_VENV := .venv-run
RUN_STAMP := $(RUN_VENV)/.installed
# the floors: pyproject's lower bounds pinned (constraints-floor.txt), the suite run on them
FLOOR_VENV := .venv-floor
FLOOR_STAMP := $(FLOOR_VENV)/.installed
# the engine cross-checks need the optional engines extra, tested at the lock's versions only
FLOOR_IGNORE := --ignore=tests/test_engine_pinocchio.py --ignore=tests/test_servo_mujoco.py
PYTEST_WORKERS ?= 2

.PHONY: venv run warm test test-floor lock bench clean browser js postgres

# Debian's chromium for the report's browser tests (tests/test_report.py); skipped when present
CHROMIUM := /usr/bin/chromium

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,engines]'
	touch $(STAMP)

venv: $(STAMP)

$(RUN_STAMP): pyproject.toml requirements-lock.txt
	$(PY) -m venv $(RUN_VENV)
	$(RUN_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(RUN_VENV)/bin/python -m pip install --quiet -r requirements-lock.txt
	$(RUN_VENV)/bin/python -m pip install --quiet --no-deps .
	$(MAKE) --no-print-directory warm
	touch $(RUN_STAMP)

# the kernels are built on first use (docs/setup.md gives the cost): build them once
warm:
	@echo "building the compiled kernels (a one-time cost, see docs/setup.md)"
	@start=$$(date +%s); \
	$(RUN_VENV)/bin/wingalign warm && \
	echo "compiled kernels ready after $$(( $$(date +%s) - start )) s"

run: $(RUN_STAMP)
	$(RUN_VENV)/bin/wingalign simulate cells/paper-2009-limits.toml --out out/paper-2009 --report --force
	$(RUN_VENV)/bin/wingalign simulate --out out/paper-2009-fig5 --force

# regenerate the lock file from a fresh runtime install of the newest versions (then run `make test`)
lock:
	rm -rf .venv-lock && $(PY) -m venv .venv-lock
	.venv-lock/bin/python -m pip install --quiet --upgrade pip
	.venv-lock/bin/python -m pip install --quiet .
	.venv-lock/bin/python -m pip freeze --exclude wingalign > requirements-lock.txt
	rm -rf .venv-lock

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

# node-opcua-client for the OPC UA interoperability test (tests/test_opcua_nodeopcua.py), as locked in tests/js
JS_STAMP := tests/js/node_modules/.installed
$(JS_STAMP): tests/js/package.json tests/js/package-lock.json
	@if command -v npm >/dev/null 2>&1; then \
	  cd tests/js && npm ci --no-audit --no-fund --loglevel=error && touch node_modules/.installed; \
	else echo "note: npm is missing: the node-opcua test skips (it fails when CI is set)"; fi

js: $(JS_STAMP)

# Debian's PostgreSQL server for the records tests on PostgreSQL (tests/test_records_postgres.py starts its own cluster)
postgres:
	@if ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1; then :; \
	elif [ "$$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then \
	  echo "note: PostgreSQL's server is missing and cannot be installed here (needs root and apt-get): its tests skip (they fail when CI is set)"; \
	else \
	  echo "installing Debian's postgresql for the records tests"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq postgresql >/dev/null; \
	fi

test: $(STAMP) browser js postgres
	$(BIN)/python -m pytest -n $(PYTEST_WORKERS)

$(FLOOR_STAMP): pyproject.toml constraints-floor.txt
	$(PY) -m venv $(FLOOR_VENV)
	$(FLOOR_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(FLOOR_VENV)/bin/python -m pip install --quiet -e '.[test]' -c constraints-floor.txt
	touch $(FLOOR_STAMP)

test-floor: $(FLOOR_STAMP) browser js postgres
	$(FLOOR_VENV)/bin/python -m pytest -n $(PYTEST_WORKERS) $(FLOOR_IGNORE)

bench: $(STAMP)
	@set -e; for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f; done

clean:
	rm -rf $(VENV) $(RUN_VENV) $(FLOOR_VENV) out
