# aquasim top-level workflow. Two commands do all set-up on a fresh machine:
#   make demo   install missing Debian packages, build, run the default
#               experiment (thesis Figure 6.5b), write its results and figure
#   make test   the same set-up, then the whole test suite
BUILD   ?= build
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
AQUASIM := $(BUILD)/src/aquasim
DEMO    ?= experiments/thesis/fig6_5b.yaml
DEMO_NAME := $(basename $(notdir $(DEMO)))

.PHONY: view video study-videos all help demo program docs test check test-packages asan-build sanitizers tsan fuzz build configure bootstrap schema format clean figures thesis-figures \
        reproduction studies study-figures walking walking-figures searches search-figures install deb

# Every thesis experiment -> results/NAME.h5 -> figures/NAME.png (the
# four-trace view, one panel per run) and figures/NAME_metrics.png.
THESIS_EXPERIMENTS := $(wildcard experiments/thesis/*.yaml)
THESIS_NAMES := $(basename $(notdir $(THESIS_EXPERIMENTS)))
JOINT_NAMES := $(filter-out droptest_%,$(THESIS_NAMES))
DROPTEST_NAMES := $(filter droptest_%,$(THESIS_NAMES))
THESIS_FIGURES := $(foreach n,$(THESIS_NAMES),figures/$(n).png) \
                  $(foreach n,$(filter-out fig6_1_no_load,$(JOINT_NAMES)),figures/$(n)_metrics.png)
PYTHON = $$(scripts/find-python.sh)
# The analysis package every figure script imports.
ANALYSIS_PACKAGE := $(wildcard analysis/aquasim/*.py)
# Threads per experiment; with `make -j N figures` set e.g. AQUASIM_JOBS=1.
AQUASIM_JOBS ?= 0

all: build

# What each target does, in a line.
help:
	@echo "make demo          install missing packages, build the program, run the default"
	@echo "                   experiment: results/$(DEMO_NAME).h5 and figures/$(DEMO_NAME).png"
	@echo "make test          everything CI runs: check, sanitizers, tsan, fuzz (~19 min on 2 cores)"
	@echo "make check         the test suite in the Release build (~8 min)"
	@echo "make sanitizers    the suite under ASan + UBSan (clang, build-asan-clang/)"
	@echo "make tsan          the runner under ThreadSanitizer (build-tsan/)"
	@echo "make fuzz          libFuzzer on the loader for FUZZ_SECONDS (default 60)"
	@echo "make build         the program, tests, benchmarks and replay bundle (build/)"
	@echo "make program       the program alone"
	@echo "make figures       every thesis experiment and its figures (results/, figures/)"
	@echo "make studies       the parameter studies, walks, searches and videos"
	@echo "make walking       the walks, their figures and results/walking.md"
	@echo "make searches      the searches and their figures"
	@echo "make reproduction  the thesis's claims against the results: results/reproduction.md"
	@echo "make docs          rewrite docs/walking.md and docs/reproduction.md from fresh results"
	@echo "make schema        regenerate the schema and the key and signal references"
	@echo "make view          the 3D replay page of a run: RESULTS=F.h5 [RUN=N | RUNS=A,B]"
	@echo "make video         a video of a run's replay: RESULTS=F.h5 [RUN=N] [VIDEO=OUT.mp4]"
	@echo "make install       install under PREFIX (default /usr/local); make deb: a .deb"
	@echo "make format        clang-format the sources; make clean: remove the build folders"

# A recipe that fails leaves no half-written target behind (a figure, a
# results file of a run that exits 2 or 3; exit 1, failed runs, is a result).
.DELETE_ON_ERROR:

bootstrap:
	@scripts/bootstrap.sh

# CMAKE_OPTIONS: more for CMake, e.g. -DAQUASIM_BUILD_VIEWER=OFF on a
# machine without Node.js (README, "Building without root or apt").
configure: bootstrap
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_OPTIONS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The program alone (what the demo and the figure recipes need), without the
# tests, the benchmarks or the replay page's bundle.
program: configure
	@cmake --build $(BUILD) -j $(JOBS) --target aquasim

# Installs the program, the analysis launcher (aquasim-analysis), the
# analysis scripts, schema, experiments, documents and bash completion under
# PREFIX (bin, share/aquasim, share/doc/aquasim); DESTDIR stages it.
PREFIX ?= /usr/local
install: build
	DESTDIR=$(DESTDIR) cmake --install $(BUILD) --prefix $(PREFIX)

# A Debian package of the same, $(BUILD)/aquasim_VERSION_ARCH.deb:
# `apt install ./build/aquasim_*.deb` pulls its libraries and Python packages.
deb: build
	@grep -q 'CPACK_DEBIAN_PACKAGE_MAINTAINER "[^"]' $(BUILD)/CPackConfig.cmake || { \
	  echo "make deb: the package needs a maintainer: set DEBFULLNAME and DEBEMAIL (or git's" \
	       "user.name and user.email) and rerun cmake, or pass" \
	       "-DAQUASIM_MAINTAINER='Name <email>'" >&2; exit 2; }
	cd $(BUILD) && cpack -G DEB
	@ls $(BUILD)/aquasim_*.deb

demo: program
	@mkdir -p results figures
	$(AQUASIM) run $(DEMO) -o results/$(DEMO_NAME).h5 --depfile results/$(DEMO_NAME).d
	$$(scripts/find-python.sh) analysis/plot_joint_response.py results/$(DEMO_NAME).h5 -o figures/$(DEMO_NAME).png
	@echo
	@echo "results: results/$(DEMO_NAME).h5   ($(AQUASIM) info results/$(DEMO_NAME).h5)"
	@echo "figure:  figures/$(DEMO_NAME).png"

# CI (`.ci/run`): the whole suite in the Release build, again under
# AddressSanitizer + UndefinedBehaviorSanitizer (build-asan-clang/, leak checks
# on; without the suites labelled `scripts`, which test the analysis scripts,
# documents and install with the same runs as the others), the parallel
# runner under ThreadSanitizer (build-tsan/), and the
# loader/sweep fuzzer for FUZZ_SECONDS (in the clang sanitizer build). Any failure,
# sanitizer report or fuzzer crash fails it. `make check` runs only the
# first, for quick iteration.
test: check sanitizers tsan fuzz

check: build test-packages
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# What only the tests need: a throwaway Slurm cluster (slurm-wlm, munge) and
# GNU parallel for the cluster recipes (tests/cli/test_slurm.py). Without
# root the install is skipped and those tests say they were skipped.
TEST_PACKAGES := slurm-wlm munge parallel
test-packages:
	@AQUASIM_EXTRA_PACKAGES="$(TEST_PACKAGES)" scripts/bootstrap.sh || \
	  echo "make: $(TEST_PACKAGES) not installed: the Slurm and GNU parallel tests will be skipped"

# AddressSanitizer + UndefinedBehaviorSanitizer, built with clang (-O1 -g1,
# quick to build) so that the same build holds the libFuzzer target.
ASAN_BUILD ?= build-asan-clang
CLANG_PACKAGES := clang libclang-rt-14-dev
SANITIZE := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
asan-build:
	@AQUASIM_EXTRA_PACKAGES="$(CLANG_PACKAGES)" scripts/bootstrap.sh
	@CC=clang CXX=clang++ cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DAQUASIM_BUILD_BENCHMARKS=OFF \
	  -DAQUASIM_BUILD_FUZZERS=ON -DAQUASIM_BUILD_VIEWER=OFF -DCMAKE_CXX_FLAGS="$(SANITIZE)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE)" >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS)

# Under the sanitizers, two long numerical checks (100 s of undamped drop
# for energy drift, Euler's order of convergence to CVODE at steps down to
# 4 us) are left to the Release build: their code is the drop's and the
# walk's, which the shorter tests run here too.
SANITIZER_SKIP := Over100s|EulerConvergesToCvodeAtFirstOrder
sanitizers: asan-build test-packages
	@cd $(ASAN_BUILD) && AQUASIM_QUICK_TESTS=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -LE scripts -E '$(SANITIZER_SKIP)'

# `make figures` builds the program first, then (in a sub-make that sees the
# fresh binary) only what is out of date: touching one experiment, or a base
# it extends (results/NAME.d), reruns just the experiments that read it.
figures: program
	@$(MAKE) --no-print-directory thesis-figures

thesis-figures: $(THESIS_FIGURES)

# Results are kept, not deleted as intermediates of the figure chain.
.PRECIOUS: results/%.h5

# One experiment file -> its results file and depfile, next to each other
# (the recipe of every results/ rule). Exit code 1 (some run failed, or a
# search did not answer) still leaves a complete results file.
define RUN_EXPERIMENT
@mkdir -p $(@D)
$(AQUASIM) run $< -o $@ --depfile $(basename $@).d --quiet --resume-or-restart $(if $(filter-out 0,$(AQUASIM_JOBS)),-j $(AQUASIM_JOBS)) || [ $$? -eq 1 ]
endef

results/%.h5: experiments/thesis/%.yaml $(AQUASIM)
	$(RUN_EXPERIMENT)

figures/%_metrics.png: results/%.h5 analysis/plot_metrics.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures
	$(PYTHON) analysis/plot_metrics.py $< -o $@ >/dev/null

# Hexapod drop tests (droptest_*) get their own time plots.
$(foreach n,$(DROPTEST_NAMES),figures/$(n).png): figures/%.png: results/%.h5 analysis/plot_droptest.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures
	$(PYTHON) analysis/plot_droptest.py $< -o $@ >/dev/null

$(foreach n,$(JOINT_NAMES),figures/$(n).png): figures/%.png: results/%.h5 analysis/plot_joint_response.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures
	$(PYTHON) analysis/plot_joint_response.py $< -o $@ --thesis-scales >/dev/null

-include $(wildcard results/*.d)

# The drop-test studies: experiments/studies/*.yaml -> results/studies/ ->
# figures/studies/NAME.png (study plots) and NAME_runs.png (time plots).
# Integrator studies (integrators*.yaml) -> work-precision diagrams; studies
# without a numeric sweep get only their time plots.
UNSWEPT_STUDIES := omega_cross_r servo_crouch servo_lift_leg
INTEGRATOR_STUDIES := $(basename $(notdir $(wildcard experiments/studies/integrators*.yaml)))
DROP_STUDIES := $(filter-out $(INTEGRATOR_STUDIES),$(basename $(notdir $(wildcard experiments/studies/*.yaml))))
STUDY_FIGURES := $(foreach n,$(DROP_STUDIES),figures/studies/$(n)_runs.png) \
                 $(foreach n,$(filter-out $(UNSWEPT_STUDIES),$(DROP_STUDIES)),figures/studies/$(n).png) \
                 $(foreach n,$(INTEGRATOR_STUDIES),figures/studies/$(n).png) \
                 figures/studies/joint_models.png figures/studies/rotor_inertia.png

studies: build
	@$(MAKE) --no-print-directory study-figures walking-figures search-figures study-videos

study-figures: $(STUDY_FIGURES)

.PRECIOUS: results/studies/%.h5
results/studies/%.h5: experiments/studies/%.yaml $(AQUASIM)
	$(RUN_EXPERIMENT)

figures/studies/%_runs.png: results/studies/%.h5 analysis/plot_droptest.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/studies
	$(PYTHON) analysis/plot_droptest.py $< -o $@ >/dev/null

# Servo against spring-damper joints under the same drops (issue 8).
figures/studies/joint_models.png: results/studies/servo_drop_height.h5 results/studies/spring_damper_drops.h5 analysis/plot_joint_models.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/studies
	$(PYTHON) analysis/plot_joint_models.py results/studies/servo_drop_height.h5 results/studies/spring_damper_drops.h5 -o $@ >/dev/null

# The servo robot with and without its rotors' inertia (issue 17).
ROTOR_STUDIES := results/studies/servo_drop_height.h5 results/studies/servo_rotor_drops.h5 results/studies/servo_rotor_inertia.h5
figures/studies/rotor_inertia.png: $(ROTOR_STUDIES) analysis/plot_rotor_inertia.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/studies
	$(PYTHON) analysis/plot_rotor_inertia.py $(ROTOR_STUDIES) -o $@ >/dev/null

$(foreach n,$(INTEGRATOR_STUDIES),figures/studies/$(n).png): figures/studies/%.png: results/studies/%.h5 analysis/plot_work_precision.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/studies
	$(PYTHON) analysis/plot_work_precision.py $< -o $@ >/dev/null

$(foreach n,$(DROP_STUDIES),figures/studies/$(n).png): figures/studies/%.png: results/studies/%.h5 analysis/plot_drop_study.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/studies
	$(PYTHON) analysis/plot_drop_study.py $< -o $@ >/dev/null

-include $(wildcard results/studies/*.d)

# The searches: experiments/searches/*.yaml -> results/searches/ ->
# figures/searches/NAME.png (how each bisection reached its boundary, the
# boundary across a sweep, the optimiser's progress). A search that does not
# answer exits 1 and keeps its runs; the figure still shows why.
SEARCH_NAMES := $(basename $(notdir $(wildcard experiments/searches/*.yaml)))
SEARCH_FIGURES := $(foreach n,$(SEARCH_NAMES),figures/searches/$(n).png)

searches: program
	@$(MAKE) --no-print-directory search-figures

search-figures: $(SEARCH_FIGURES)

.PRECIOUS: results/searches/%.h5
results/searches/%.h5: experiments/searches/%.yaml $(AQUASIM)
	$(RUN_EXPERIMENT)

figures/searches/%.png: results/searches/%.h5 analysis/plot_search.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/searches
	$(PYTHON) analysis/plot_search.py $< -o $@ >/dev/null

-include $(wildcard results/searches/*.d)

# The walking experiments: experiments/walking/*.yaml -> results/walking/ ->
# figures/walking/NAME.png (footfall diagram, path, attitude, stability
# margin, currents); `make walking` also writes results/walking.md, the
# report (docs/walking.md with its tables from these results); `make docs`
# rewrites the tracked docs/walking.md and docs/reproduction.md.
WALKING_NAMES := $(basename $(notdir $(wildcard experiments/walking/*.yaml)))
WALKING_FIGURES := $(foreach n,$(WALKING_NAMES),figures/walking/$(n).png)

walking: program
	@$(MAKE) --no-print-directory walking-figures
	@cp docs/walking.md results/walking.md.tmp && \
	  $(PYTHON) analysis/walking_report.py --results results/walking --update results/walking.md.tmp && \
	  mv results/walking.md.tmp results/walking.md

walking-figures: $(WALKING_FIGURES)

.PRECIOUS: results/walking/%.h5
results/walking/%.h5: experiments/walking/%.yaml $(AQUASIM)
	$(RUN_EXPERIMENT)

figures/walking/%.png: results/walking/%.h5 analysis/plot_walk.py $(ANALYSIS_PACKAGE)
	@mkdir -p figures/walking
	$(PYTHON) analysis/plot_walk.py $< -o $@ --max-runs 4 >/dev/null

-include $(wildcard results/walking/*.d)

# The 3D replay in the browser (analysis/view.py, docs/viewer.md) and its
# video (viewer/tools/record.mjs: headless Chromium frame by frame, ffmpeg):
#   make view  RESULTS=F.h5 [RUN=N | RUNS=A,B] [VIEW_ARGS=...]  -> figures/views/
#   make video RESULTS=F.h5 [RUN=N] [FPS=30] [SIZE=1280x720] [SPEED=1]
#              [START=T] [END=T] [CAMERA=oblique|side|front|top] [VIDEO=OUT.mp4]
# VIEW_ARGS passes view.py options (--experiment-dir DIR for a height map).
RUN ?= 0
FPS ?= 30
SIZE ?= 1280x720
SPEED ?= 1
CAMERA ?= oblique
VIEW_NAME = $(basename $(notdir $(RESULTS)))_$(if $(RUNS),runs$(subst $(comma),_,$(RUNS)),run$(RUN))
VIDEO ?= figures/videos/$(VIEW_NAME).mp4
comma := ,
VIEWER_DEPS := $(BUILD)/viewer/aquasim-viewer.js analysis/view.py $(ANALYSIS_PACKAGE) \
               viewer/tools/record.mjs viewer/tools/browser.mjs
RECORD_OPTIONS = --fps $(FPS) --width $(word 1,$(subst x, ,$(SIZE))) --height $(word 2,$(subst x, ,$(SIZE))) \
                 --speed $(SPEED) --camera $(CAMERA) $(if $(START),--start $(START)) $(if $(END),--end $(END))

view: build
	@test -n "$(RESULTS)" || { echo "make view: give RESULTS=FILE.h5 [RUN=N | RUNS=A,B]" >&2; exit 2; }
	@mkdir -p figures/views
	$(PYTHON) analysis/view.py $(RESULTS) $(if $(RUNS),--runs $(RUNS),--run $(RUN)) -o figures/views/$(VIEW_NAME).html $(VIEW_ARGS)

# One page and its video: $(1) results file, $(2) run, $(3) the .mp4 (its
# page beside it), $(4) record.mjs options. Neither writes over the results
# file, the page or a device (--input names the results file to record.mjs).
define RECORD_VIDEO
@mkdir -p $(dir $(3))
$(PYTHON) analysis/view.py $(1) --run $(2) -o $(basename $(3)).html $(VIEW_ARGS)
node viewer/tools/record.mjs $(basename $(3)).html $(3) --input $(1) $(4)
endef

video: build
	@test -n "$(RESULTS)" || { echo "make video: give RESULTS=FILE.h5 [RUN=N] [FPS=] [SIZE=WxH] [SPEED=]" >&2; exit 2; }
	$(call RECORD_VIDEO,$(RESULTS),$(RUN),$(VIDEO),$(RECORD_OPTIONS))

# `make studies` adds three short videos: the C++ droptest (its 50 ms
# update fails at 1.95 s), a tilted drop at the Lisp prototype's 10 ms
# update (tilt.yaml run 17: roll 20°, pitch 10°) and the tripod walk.
STUDY_VIDEOS := figures/videos/droptest_cpp.mp4 figures/videos/tilted_drop.mp4 figures/videos/tripod_walk.mp4
STUDY_VIDEO_OPTIONS := --fps 30 --width 1280 --height 720
study-videos: $(STUDY_VIDEOS)
figures/videos/droptest_cpp.mp4: results/droptest_cpp.h5 $(VIEWER_DEPS)
	$(call RECORD_VIDEO,$<,0,$@,$(STUDY_VIDEO_OPTIONS) --camera oblique)
figures/videos/tilted_drop.mp4: results/studies/tilt.h5 $(VIEWER_DEPS)
	$(call RECORD_VIDEO,$<,17,$@,$(STUDY_VIDEO_OPTIONS) --camera front --end 6)
figures/videos/tripod_walk.mp4: results/walking/tripod_flat.h5 $(VIEWER_DEPS)
	$(call RECORD_VIDEO,$<,0,$@,$(STUDY_VIDEO_OPTIONS) --camera oblique --speed 2)

# The generated tables of docs/reproduction.md from fresh results, in
# results/reproduction.md; `make docs` rewrites the tracked document.
reproduction: figures
	@$(MAKE) --no-print-directory search-figures
	@cp docs/reproduction.md results/reproduction.md.tmp && \
	  $(PYTHON) analysis/reproduction.py --results results --update results/reproduction.md.tmp && \
	  mv results/reproduction.md.tmp results/reproduction.md

# Rewrites the tracked documents' generated tables (docs/walking.md,
# docs/reproduction.md) from fresh results: the one recipe that edits docs/.
docs: walking reproduction
	cp results/walking.md docs/walking.md
	cp results/reproduction.md docs/reproduction.md
	@echo "docs/walking.md and docs/reproduction.md rewritten from results/ (git diff docs/)"

# Regenerates the checked-in schema from the loader's declaration.
schema: build
	$(AQUASIM) schema -o schemas/experiment.schema.json
	$(AQUASIM) schema --format markdown -o docs/experiment-keys.md
	$(AQUASIM) schema --format signals -o docs/signals.md

format:
	@clang-format -i $$(git ls-files 'src/*.h' 'src/*.cc' 'tests/*.cc' 'tests/*.h')

# ThreadSanitizer on the parallel runner: its unit test and a 2-thread sweep
# through the program (not part of `make test`: another 4-minute build).
# ThreadSanitizer on the parallel runner: its unit tests (a target of their
# own, so that only they are built) and a real 2-thread sweep through the
# program, HDF5 writer, checkpoints and merge included.
TSAN_BUILD ?= build-tsan
TSAN := -fsanitize=thread
tsan: bootstrap
	@cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DAQUASIM_BUILD_BENCHMARKS=OFF -DAQUASIM_BUILD_VIEWER=OFF -DCMAKE_CXX_FLAGS="$(TSAN)" -DCMAKE_EXE_LINKER_FLAGS="$(TSAN)" >/dev/null
	@cmake --build $(TSAN_BUILD) -j $(JOBS) --target aquasim aquasim_runner_tests
	TSAN_OPTIONS=halt_on_error=1 $(TSAN_BUILD)/tests/aquasim_runner_tests
	@tmp=$$(mktemp -d) && TSAN_OPTIONS=halt_on_error=1 $(TSAN_BUILD)/src/aquasim run \
	  tests/data/scale/gain_sweep.yaml -o $$tmp/tsan.h5 -j 2 -q --checkpoint-every 5 && \
	  rm -rf $$tmp && echo "tsan: no reports"

# libFuzzer on the experiment loader and sweep expansion for FUZZ_SECONDS
# (seeds: every experiment and bad input, and fuzz/seeds/: a height map
# sweep and "#x" inputs the harness expands into flow lists of 10^5 scalars;
# dictionary: fuzz/yaml.dict, YAML anchors, aliases, tags and the harness's
# height maps among it), in the sanitizer build. A crash
# stops with exit 1 and leaves the reproducer in $(ASAN_BUILD)/.
FUZZ_SECONDS ?= 60
fuzz: asan-build
	@rm -rf $(ASAN_BUILD)/corpus && mkdir -p $(ASAN_BUILD)/corpus && \
	  for f in $$(find experiments tests/data/bad -name '*.yaml') fuzz/seeds/*; do \
	    cp "$$f" "$(ASAN_BUILD)/corpus/$$(echo "$$f" | tr / _)"; done
	cd $(ASAN_BUILD) && ./fuzz/aquasim_fuzz_experiment -max_total_time=$(FUZZ_SECONDS) \
	  -dict=$(CURDIR)/fuzz/yaml.dict -max_len=4096 -timeout=30 -rss_limit_mb=4096 \
	  -print_final_stats=1 corpus

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD)
