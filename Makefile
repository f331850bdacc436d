# Thin wrappers over scripts/; see README.md.
SCENARIO ?= src/landing_sim/config/scenarios/paper.yaml
TRIALS   ?= 20
OUT      ?= out/eval
SEED     ?= 1
SEEDS    ?= 10
N        ?= 100
RANDOM_OUT ?= out/eval_random
FAULTS_OUT ?= out/faults
# SANITIZE=1: ASan + UBSan build and test in catkin_ws_sanitize (scripts/env.sh);
# exported so that `make test SANITIZE=1` reaches the scripts.
SANITIZE ?= 0
export SANITIZE

.PHONY: deps build test demo eval eval-random faults bench lint fuzz clean
deps:
	scripts/install-deps
build: deps
	scripts/build
test:
	scripts/test
demo: build
	scripts/demo --scenario "$(SCENARIO)" --seed "$(SEED)"
eval: build
	scripts/eval --scenario "$(SCENARIO)" --trials "$(TRIALS)" --out "$(OUT)"
# N feasible random scenarios (scripts/random_scenarios.py), generator seed SEED.
eval-random: build
	scripts/eval-random --n "$(N)" --seed "$(SEED)" --out "$(RANDOM_OUT)"
faults: build
	scripts/faults --seeds "$(SEEDS)" --out "$(FAULTS_OUT)"
bench: build
	scripts/bench
lint:
	scripts/lint
# libFuzzer targets on the ROS-free cores (clang, not catkin); FUZZ_RUNS=N per target.
fuzz: deps
	scripts/fuzz
clean:
	rm -rf catkin_ws/build catkin_ws/devel catkin_ws_sanitize/build catkin_ws_sanitize/devel
