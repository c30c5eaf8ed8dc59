# quadfuzz: the two commands a newcomer needs.
#   make test   install what is missing, configure, build, run every test
#   make run    (arrives with the end-to-end scenario)
# Other targets: deps, build, asan, format, clean.

PRESET ?= default

.PHONY: all deps build test asan format clean

all: build

deps:
	@tools/install-deps --check >/dev/null 2>&1 || tools/install-deps

build: deps
	cmake --preset $(PRESET)
	cmake --build --preset $(PRESET)

test: build
	ctest --preset $(PRESET)

asan: deps
	cmake --workflow --preset asan

format:
	git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build
