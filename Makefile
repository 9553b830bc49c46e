# embryo-viewer: `make run` opens the main job on the bundled demo, `make test` runs the tests.
# Both create .venv and install what is missing (Python packages; as root, the
# Debian packages for the virtual screen, Node.js and Chromium); `make test` also
# installs the npm packages of web/.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
WEB    := web/node_modules/.installed-stamp

.PHONY: run test lint system-deps benchmarks docs-figures caches web-player clean

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $(STAMP)

system-deps:
	@bash scripts/system-deps.sh

# the JavaScript of the web output and its tests (npm, pinned by web/package-lock.json)
$(WEB): web/package.json web/package-lock.json
	cd web && npm ci --silent --no-audit --no-fund
	@touch $(WEB)

# the web player's script, bundled with three.js into the package (committed, so that
# an installed embryo-viewer needs no Node.js); a test checks it matches its sources
web-player: $(WEB)
	node web/build-player.mjs embryo_viewer/share/web

run: $(STAMP)
	$(BIN)/embryo-viewer

lint: $(STAMP)
	$(BIN)/python -m ruff check embryo_viewer tests benchmarks
	$(BIN)/lint-imports --no-cache
	$(BIN)/python -m mypy

test: $(STAMP) system-deps $(WEB) lint
	$(BIN)/python -m pytest

# the saved builds shipped beside the bundled projects (needed after a change to core/)
caches: $(STAMP)
	$(BIN)/embryo-viewer precompute resources/demo/limb/limb.evp.json
	$(BIN)/embryo-viewer precompute resources/embryo/limb_18_23.evp.json
	$(BIN)/embryo-viewer precompute resources/embryo/chain_13_23.evc.json

benchmarks: $(STAMP)
	$(BIN)/python benchmarks/run_all.py

docs-figures: $(STAMP)
	$(BIN)/embryo-viewer fig3 -o docs/img/fig3.png
	$(BIN)/embryo-viewer fig4 resources/demo/limb/limb.evp.json -o docs/img/fig4.png
	$(BIN)/embryo-viewer fig4 resources/embryo/limb_18_23.evp.json -o docs/img/fig4_limb_18_23.png
	$(BIN)/embryo-viewer fig5 resources/embryo/limb_18_23.evp.json -o docs/img/fig5.png
	$(BIN)/embryo-viewer fig6 resources/embryo/stage18_19.evp.json -o docs/img/fig6.png
	$(BIN)/python scripts/pleat_figure.py resources/embryo/stage14_15.evp.json -o docs/img/pleats.png
	$(BIN)/python scripts/finger_figure.py resources/embryo/stage22_23.evp.json -o docs/img/fingers.png
	EMBRYO_VIEWER_DOC_SHOTS=docs/img $(BIN)/python -m pytest -q -n0 \
		tests/web/test_player.py::test_the_chain_page_scrubs_13_to_23_offline

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache
