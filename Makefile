# Thin wrapper over the scripts: the scripts are the source of truth (README quick start, CI).
BUILD ?= build

.PHONY: deps build test run bench docs-ref

deps:  ## install missing Debian packages
	bash scripts/install-deps.sh

build:  ## configure and build in ./build (Release)
	bash scripts/build.sh

test:  ## build and run the whole test suite (what .ci/run does)
	bash scripts/run-tests.sh

run:  ## build rota and run the shipped examples (forward flight, section, modes, hover, optimization)
	bash scripts/run-example.sh

bench: build  ## run every benchmark program built from bench/*.cpp
	@set -e; for src in bench/*.cpp; do \
	  exe=$(BUILD)/$$(basename $$src .cpp); \
	  if [ -x $$exe ]; then echo "== $$exe"; $$exe --benchmark_format=console; fi; \
	done

docs-ref: build  ## regenerate docs/case-reference.md from the schema declared in code
	$(BUILD)/rota schema > docs/case-reference.md.tmp && mv docs/case-reference.md.tmp docs/case-reference.md
