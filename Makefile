# quadfuzz: the two commands a newcomer needs.
#   make test   install what is missing, configure, build, run every test
#   make run    install what is missing, build, play the attacker scenario and a 4 v 4 match
#               headless in ODE, write their LCM logs and plots to out/
#   make cross  the on-robot targets (mipsel, armhf, aarch64, big-endian mips): cross-build the
#               core and quadfuzz-robot, run their tests under qemu-user, footprint of the
#               on-robot build (mipsel -Os)
#   make footprint  the whole footprint table: mipsel, armhf, aarch64 at -Os and -O2
#   make asan   AddressSanitizer + UndefinedBehaviorSanitizer build (clang) and every test, the
#               libFuzzer targets' short runs included (ctest label fuzz)
#   make tsan   ThreadSanitizer build of the threaded parts and their tests (label tsan)
# Other targets: deps, build, format, clean.

PRESET ?= default

.PHONY: all deps build test run asan tsan cross footprint format clean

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
	build/$(PRESET)/bin/quadfuzz sim --scenario config/attacker.toml --config config/robot.toml --gait config/gait.toml --log $(OUT)/attacker.lcm \
	  --samples $(OUT)/attacker_steps.csv
	tools/plot-run $(OUT)/attacker_steps.csv $(OUT)
	build/$(PRESET)/bin/quadfuzz match --scenario config/match.toml --config config/robot.toml --gait config/gait.toml --log $(OUT)/match.lcm \
	  --paths $(OUT)/match_paths.csv
	tools/plot-match $(OUT)/match_paths.csv $(OUT)

asan: deps
	cmake --workflow --preset asan

tsan: deps
	cmake --workflow --preset tsan

# preset:triplet; LCM for quadfuzz-robot comes from Debian's packages of the target
# (tools/fetch-target-lcm; exit 3: Debian has none, as for mips, and the core is built alone).
CROSS ?= mipsel:mipsel-linux-gnu armhf:arm-linux-gnueabihf aarch64:aarch64-linux-gnu mips:mips-linux-gnu
cross:
	@tools/install-deps --cross --check >/dev/null 2>&1 || tools/install-deps --cross
	@set -e; for pt in $(CROSS); do p=$${pt%%:*}; t=$${pt#*:}; \
	  rc=0; tools/fetch-target-lcm $$t build/target-lcm/$$t || rc=$$?; \
	  if [ $$rc -ne 0 ] && [ $$rc -ne 3 ]; then exit $$rc; fi; \
	  echo "== $$p"; s=$$(date +%s); cmake --workflow --preset $$p; \
	  echo "== $$p: configure, build and test in $$(( $$(date +%s) - s )) s"; done
	tools/footprint-report --targets mipsel --opts Os --out $(OUT)

footprint:
	@tools/install-deps --cross --check >/dev/null 2>&1 || tools/install-deps --cross
	tools/footprint-report --out $(OUT)

format:
	git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build out
