# Quick start targets (see README). Everything builds into the ignored folder .ws/ (or .ws-<sanitizer>/).
SHELL := /bin/bash
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)

SANITIZE ?=
FUZZ_SECONDS ?= 60
MINUTES ?= 10
comma := ,
WS := $(if $(SANITIZE),.ws-$(subst $(comma),-,$(SANITIZE)),.ws)

.PHONY: setup build test demo bench fuzz soak clean

setup:
	@bash scripts/setup

build: setup
	@WS=$(WS) SANITIZE=$(SANITIZE) bash scripts/build

test: build
	@WS=$(WS) SANITIZE=$(SANITIZE) bash scripts/run_tests

demo: build
	@WS=$(WS) bash scripts/demo

bench: setup
	@WS=.ws-release bash scripts/build && WS=.ws-release bash scripts/bench

fuzz: setup
	@FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/fuzz

soak: build
	@WS=$(WS) MINUTES=$(MINUTES) bash scripts/soak

clean:
	rm -rf .ws .ws-*
