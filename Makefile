# The two commands of the README: `make run` and `make test`. Both install missing Debian
# packages, configure a Release build in build/, and build.
BUILD ?= build
JOBS ?= $(shell nproc)
PYTHON ?= /usr/bin/python3
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=$(PYTHON) -DPYTHON_EXECUTABLE=$(PYTHON)

.PHONY: all deps configure build run test report bench format tidy clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job needs only the brace executable and the libraries it links (tests, benchmarks and
# the Python module are built by `make test` / `make bench`).
run: configure
	@cmake --build $(BUILD) --target brace -j $(JOBS)
	@$(BUILD)/apps/brace/brace run

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The verification report (build/report/report.md and report.html) from the verification tests.
report: build
	@bash scripts/make_report.sh $(BUILD)

bench: build
	@bash bench/run.sh $(BUILD)

format: configure
	@cmake --build $(BUILD) --target format

tidy: configure
	@cmake --build $(BUILD) --target tidy

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
