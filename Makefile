# Two commands on a fresh machine: `make chat` and `make test`. Both set everything up first.
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed

.PHONY: chat test setup render-deps browser models voice clean

chat: setup
	$(BIN)/handover chat $(ARGS)

test: setup browser voice
	$(BIN)/python -m pytest $(PYTEST_ARGS)

setup: $(INSTALLED) render-deps models

$(INSTALLED): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]" --config-settings editable_mode=compat
	@touch $@

# Mesa's Vulkan driver lets SAPIEN render on a CPU; it needs root and apt (Debian bookworm).
render-deps:
	@if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null && [ -x .ci/install-render.sh ]; then \
		.ci/install-render.sh; \
	elif ! ldconfig -p 2>/dev/null | grep -q libvulkan.so.1; then \
		echo "notice: no Vulkan loader; the simulation will run physics-only (run .ci/install-render.sh as root to render)"; \
	fi

# Headless Chromium loads the HTML report in its test (skipped, with a reason, without it).
browser:
	@if command -v chromium >/dev/null; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		export DEBIAN_FRONTEND=noninteractive; apt-get update -qq && \
		apt-get install -y -qq --no-install-recommends chromium >/dev/null && echo "installed chromium"; \
	else echo "notice: no chromium; the report's browser test will be skipped"; fi

# Robot assets from the mani-skill wheel, the NLU model, ranker weights: built when missing or stale.
models: $(INSTALLED)
	@if [ -f sim/assets.py ]; then $(BIN)/python -m sim.assets; fi
	$(BIN)/handover train --if-needed

# The voice path (chat --voice, transcribe, voice-bench) is an extra, so `make chat` stays lean;
# `make test` installs it to test it. Debian's espeak-ng, sox, libportaudio2 when run as root.
voice: $(VENV)/.voice-installed
	@sh .ci/install-voice.sh

$(VENV)/.voice-installed: pyproject.toml $(INSTALLED)
	$(BIN)/python -m pip install --quiet -e ".[test,voice]" --config-settings editable_mode=compat
	@touch $@

clean:
	rm -rf $(VENV)  # built models stay in ~/.cache/handover (HANDOVER_CACHE)
