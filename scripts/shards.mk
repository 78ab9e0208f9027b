# Runs one experiment as N shards with make's job server, then merges them:
#
#   make -f scripts/shards.mk EXPERIMENT=experiments/studies/tilt.yaml \
#        OUT=results/tilt.h5 SHARDS=8 -j 8
#
# Each shard is its own target (results/tilt.h5.shards/shard-K-of-N.h5),
# so an interrupted make resumes at the shards still missing; a shard whose
# runs partly failed (exit 1) still counts as made, its failures are in
# the merged file.
# The program: the clone's build if there is one here, else aquasim on PATH
# (an installed copy: PREFIX/share/aquasim/shards.mk).
AQUASIM ?= $(if $(wildcard build/src/aquasim),build/src/aquasim,aquasim)
SHARDS ?= 4
ifndef EXPERIMENT
$(error set EXPERIMENT=path/to/experiment.yaml)
endif
ifndef OUT
$(error set OUT=path/to/results.h5)
endif
SHARD_DIR := $(OUT).shards
SHARD_FILES := $(foreach k,$(shell seq 1 $(SHARDS)),$(SHARD_DIR)/shard-$(k)-of-$(SHARDS).h5)

$(OUT): $(SHARD_FILES)
	$(AQUASIM) merge $^ -o $@ -q

$(SHARD_DIR)/shard-%-of-$(SHARDS).h5: $(EXPERIMENT) | $(SHARD_DIR)
	$(AQUASIM) run $(EXPERIMENT) -o $@ --shard $*/$(SHARDS) --allow-empty-shard -j 1 --resume-or-restart -q || test $$? -eq 1

$(SHARD_DIR):
	mkdir -p $@
