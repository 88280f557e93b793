# dvlc: the two commands of README.md are `make demo` and `make test`.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
PACKAGES := $(shell grep -v '^\#' tools/debian-packages.txt)
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
CTEST_ARGS ?=

.PHONY: deps build demo test test-asan fuzz install clean bench e2e

# Install the Debian packages that are missing (apt-get update first).
deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing:" $$missing; \
	  $(SUDO) apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends $$missing; \
	else echo "make deps: all $(words $(PACKAGES)) packages present"; fi

# The code of RelWithDebInfo (-O2, NDEBUG) without its debug information: each
# file compiles in about two thirds of the time and the links shrink from
# 150 MB binaries. For a debugger:
#   cmake -S . -B build-dbg -DCMAKE_BUILD_TYPE=RelWithDebInfo
$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
	  -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG"

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BUILD)/bin/dvlc demo --out out/demo

test: build
	cd $(BUILD) && ctest -LE 'bench|e2e' --output-on-failure -j$(JOBS) $(CTEST_ARGS)

# The end-to-end missions alone: the HTTP missions (live run and replay) and
# the multiprocess launches (all also part of `make test`). A test labelled
# e2e would be kept out of `make test`; none is today.
e2e: build
	cd $(BUILD) && ctest -R '^backends_e2e|^MultiprocessMission' --output-on-failure

bench: build
	cd $(BUILD) && ctest -L bench --output-on-failure -V

# The unit and integration tests built with AddressSanitizer and
# UndefinedBehaviorSanitizer (Debug, -O1 -g1), plus the fuzz corpus replays: any
# report fails the test (halt_on_error, UBSan stack traces, leaks checked).
# No suppressions: the one third-party report (OMPL freeing an Eigen matrix
# that our code had allocated with Eigen's ASan-only handmade aligned malloc)
# is fixed at its cause in CMakeLists.txt (EIGEN_MALLOC_ALREADY_ALIGNED=1).
# Left out, and why:
#  - label multiprocess: whole missions of dvlc-world + dvlcd processes on
#    DDS; timing-bound (world ack timeouts, liveliness), minutes each under
#    ASan -- they run in `make test`;
#  - MapperReference.*: the fast mapper against plain OctoMap on large scans,
#    over their 120 s timeout under ASan (the mapper's own tests,
#    test_mapping, stay in);
#  - RunThreads.*: three whole home missions (1, 2 and 3 threads), over its
#    timeout under ASan (the same mission code runs in the fault and
#    capability missions, which stay in);
#  - backends_checked_by_home_http: the backends issue's "Checked by"
#    commands, a whole home mission whose reply times are the measured HTTP
#    latencies (slow and load-dependent under ASan); the same client and
#    mission code runs in the backends_e2e_* missions, which stay in;
#  - the libFuzzer runs (clang's ASan: `make fuzz`), bench and e2e.
# CI (.ci/run) runs it after `make test`. Measured on the 2-core dev machine
# from a cold cache: build 25 min, this selection 14.5 min (-j2; the longest:
# the home missions over HTTP, the fault and CAN missions): 541 tests, none
# failed (the 5 SocketCAN ones skip without vcan0).
# ASAN_CTEST_ARGS narrows it further (e.g. -R Team).
ASAN_CTEST_ARGS ?=
ASAN_ENV := ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DDVLC_ASAN=ON
	cmake --build build-asan -j$(JOBS)
	cd build-asan && $(ASAN_ENV) \
	  ctest -L 'unit|integration|fuzz' -LE 'bench|e2e|multiprocess' -E '^MapperReference\.|^RunThreads\.|_libfuzzer$$|^backends_checked_by_home_http$$' \
	  --output-on-failure -j$(JOBS) $(ASAN_CTEST_ARGS)

# Every libFuzzer target (tests/fuzz/run_libfuzzer.sh --list) for FUZZ_SECONDS
# each, with clang, ASan and UBSan; crash inputs land in $(BUILD)/fuzz/<target>/.
# FUZZ_TARGETS narrows the list.
CLANGXX ?= clang++
FUZZ_SECONDS ?= 300
FUZZ_TARGETS ?= $(shell tests/fuzz/run_libfuzzer.sh --list)
fuzz:
	@for t in $(FUZZ_TARGETS); do \
	  tests/fuzz/run_libfuzzer.sh $(CLANGXX) $(CURDIR) $(BUILD)/fuzz/$$t $(FUZZ_SECONDS) $$t || exit 1; \
	done

# make install [PREFIX=/usr/local] [DESTDIR=staging]: binaries, prompts,
# example configuration, systemd units (lib/systemd/system under PREFIX).
PREFIX ?= /usr/local
install: build
	DESTDIR="$(DESTDIR)" cmake --install $(BUILD) --prefix $(PREFIX)

clean:
	rm -rf $(BUILD) build-asan
