# aquasim top-level workflow. Two commands do all set-up on a fresh machine:
#   make demo   install missing Debian packages, build, run the default
#               experiment (thesis Figure 6.5b), write its results and figure
#   make test   the same set-up, then the whole test suite
BUILD   ?= build
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
AQUASIM := $(BUILD)/src/aquasim
DEMO    ?= experiments/thesis/fig6_5b.yaml
DEMO_NAME := $(basename $(notdir $(DEMO)))

.PHONY: all demo test build configure bootstrap schema format clean

all: build

bootstrap:
	@scripts/bootstrap.sh

configure: bootstrap
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p results figures
	$(AQUASIM) run $(DEMO) -o results/$(DEMO_NAME).h5
	$$(scripts/find-python.sh) analysis/plot_joint_response.py results/$(DEMO_NAME).h5 -o figures/$(DEMO_NAME).png
	@echo
	@echo "results: results/$(DEMO_NAME).h5   (aquasim info results/$(DEMO_NAME).h5)"
	@echo "figure:  figures/$(DEMO_NAME).png"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Regenerates the checked-in schema from the loader's declaration.
schema: build
	$(AQUASIM) schema -o schemas/experiment.schema.json
	$(AQUASIM) schema --format markdown -o docs/experiment-keys.md

format:
	@clang-format -i $$(git ls-files 'src/*.h' 'src/*.cc' 'tests/*.cc' 'tests/*.h')

clean:
	rm -rf $(BUILD)
