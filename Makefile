# Thin wrapper: `make` builds, `make test` and `make demo` install what is missing first.
JOBS ?= 2

.PHONY: all build deps test demo clean

all: build

deps:
	./deploy/install-deps.sh

build/CMakeCache.txt:
	cmake --preset dev

build: build/CMakeCache.txt
	cmake --build --preset dev -j $(JOBS)

test: deps
	$(MAKE) build
	ctest --preset dev

demo: deps
	$(MAKE) build
	./deploy/demo.sh

clean:
	rm -rf build
