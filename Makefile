# quadfuzz: the two commands a newcomer needs.
#   make test   install what is missing, configure, build, run every test
#   make run    install what is missing, build, play the attacker scenario headless in ODE,
#               write its LCM log and plots to out/
# Other targets: deps, build, asan, format, clean.

PRESET ?= default

.PHONY: all deps build test run asan format clean

all: build

deps:
	@tools/install-deps --check >/dev/null 2>&1 || tools/install-deps

build: deps
	cmake --preset $(PRESET)
	cmake --build --preset $(PRESET)

test: build
	ctest --preset $(PRESET)

OUT ?= out
run: build
	mkdir -p $(OUT)
	build/$(PRESET)/bin/quadfuzz sim --scenario config/attacker.toml --log $(OUT)/attacker.lcm \
	  --samples $(OUT)/attacker_steps.csv
	tools/plot-run $(OUT)/attacker_steps.csv $(OUT)

asan: deps
	cmake --workflow --preset asan

format:
	git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build out
