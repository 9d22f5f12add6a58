# SPDX-License-Identifier: BSD-3-Clause
# The README's two commands:
#   make run    install missing Debian packages, build, and open the navigator's window on the
#               default map with the simulator (with no display: the default mission, headless)
#   make test   the same set-up; a check that the sources are formatted (make format formats
#               them) and clang-tidy on the .cpp files the last commit changed; every test
#               (ctest); the unit tests again built with AddressSanitizer and
#               UndefinedBehaviorSanitizer ($(BUILD_DIR)-asan); and everything built with GCC
#               and its unit tests run ($(BUILD_DIR)-gcc); and the tests of the threaded parts
#               (session, navigator, pacing, camera) under ThreadSanitizer ($(BUILD_DIR)-tsan)
# Every build precompiles the heavy third-party headers and links with lld (MARCO_PCH and
# MARCO_LLD in cmake/MarcoHelpers.cmake); the sanitizer builds carry line tables only, enough for
# their reports' file:line.
BUILD_DIR ?= build
# The main build: optimised, with line tables for debug information (file:line in backtraces
# and profiles, a fifth less compile time than full -g; MAIN_OPT_FLAGS="-O2 -g -DNDEBUG" for
# a debugger's variables).
MAIN_OPT_FLAGS ?= -O2 -gline-tables-only -DNDEBUG
# The unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (any report fails).
# alloc_dealloc_mismatch is off for Debian's libsimpleini (MRPT's INI reader), which frees with
# free() what it allocated with new[]; leaks are not checked (MRPT's and OpenCV's statics).
ASAN_DIR ?= $(BUILD_DIR)-asan
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# Everything again with GCC (the build machine's default compiler), warnings as errors, at -O1
# (its flow warnings are on from -O1) with no debug information: it is only built and
# unit-tested, and -O1 compiles in a fifth less time than -O2.
GCC_DIR ?= $(BUILD_DIR)-gcc
# The tests of what runs on threads of its own, under ThreadSanitizer (any report fails).
TSAN_DIR ?= $(BUILD_DIR)-tsan
TSAN_FLAGS := -fsanitize=thread -fno-omit-frame-pointer
TSAN_TESTS := session navigator pacing camera
# Third-party code not built for TSan (MRPT's OpenGL, Mesa, OpenCV and TBB, GDAL): see the file.
TSAN_SUPPRESSIONS := $(CURDIR)/scripts/tsan.supp
# clang-tidy looks at the .cpp files changed since $(TIDY_BASE), default HEAD~1 (make test
# TIDY_BASE=origin/main; scripts/tidy-changed.sh).
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
MARCO := $(BUILD_DIR)/apps/marco/marco
NAVIGATOR := $(BUILD_DIR)/apps/navigator/marco-navigator

.PHONY: all deps configure build build-asan build-gcc build-tsan format format-check tidy run run-headless screenshots test clean package

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(MAIN_OPT_FLAGS)" \
	  -DMARCO_WERROR=ON $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log \
	  || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# a .deb of the tools, the libraries and the shared data (CPack; dpkg-shlibdeps finds its
# dependencies on Debian's packages): $(BUILD_DIR)/marco-navigator_VERSION_amd64.deb
package: build
	@cd $(BUILD_DIR) && cpack -G DEB

# $(call sanitized,DIR,FLAGS): configures DIR with clang and the sanitizer FLAGS, at -O1, with
# line tables only for debug information (the reports' stack traces keep file:line).
define sanitized
	@cmake -S . -B $(1) -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS="$(2)" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(2)" -DCMAKE_SHARED_LINKER_FLAGS="$(2)" \
	  -DMARCO_BUILD_FUZZERS=OFF -DMARCO_WERROR=ON $(CMAKE_FLAGS) > $(1).configure.log \
	  || (cat $(1).configure.log; exit 1)
endef

build-asan: deps
	$(call sanitized,$(ASAN_DIR),$(SANITIZE_FLAGS))
	@cmake --build $(ASAN_DIR) -j $(JOBS) --target marco_unit_tests

build-gcc: deps
	@cmake -S . -B $(GCC_DIR) -G Ninja -DCMAKE_CXX_COMPILER=g++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DMARCO_BUILD_FUZZERS=OFF -DMARCO_WERROR=ON $(CMAKE_FLAGS) > $(GCC_DIR).configure.log \
	  || (cat $(GCC_DIR).configure.log; exit 1)
	@cmake --build $(GCC_DIR) -j $(JOBS)

build-tsan: deps
	$(call sanitized,$(TSAN_DIR),$(TSAN_FLAGS))
	@cmake --build $(TSAN_DIR) -j $(JOBS) --target $(foreach t,$(TSAN_TESTS),marco_$(t)_tests)

format: deps
	@bash scripts/format.sh

format-check: deps
	@bash scripts/format.sh --check

tidy: configure
	@bash scripts/tidy-changed.sh $(BUILD_DIR)

# With a display, the window on the default map with the simulator connected; with none, the
# default mission headless.
run: build
	@if [ -n "$$DISPLAY" ] && xdpyinfo >/dev/null 2>&1; then \
	  echo "make run: the navigator on maps/office with the simulator connected (close it to end)"; \
	  $(NAVIGATOR) --map maps/office/office.map --robot sim; \
	else \
	  echo "make run: no display (DISPLAY is '$$DISPLAY'): the default mission runs headless instead"; \
	  $(MAKE) --no-print-directory run-headless; \
	fi

run-headless: build
	$(MARCO) map info maps/office/office.map
	$(MARCO) map render maps/office/office.map --out $(BUILD_DIR)/office.png
	@echo "The default map (maps/office) is drawn in $(abspath $(BUILD_DIR))/office.png"
	$(MARCO) run share/missions/office_follow.ini --quiet --report $(BUILD_DIR)/office_follow.json \
	  --image $(BUILD_DIR)/office_follow.png
	@echo "A mission across it: $(abspath $(BUILD_DIR))/office_follow.png and .json"

# The README's screenshots, from the window's tests under Xvfb (share/doc/screenshots/).
screenshots: build
	@bash scripts/screenshots.sh $(BUILD_DIR)

test: format-check tidy build build-asan build-gcc build-tsan
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)
	@cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0:strict_string_checks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -L unit
	@cd $(GCC_DIR) && ctest --output-on-failure -j $(JOBS) -L unit
	@$(foreach t,$(TSAN_TESTS),TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(TSAN_SUPPRESSIONS) \
	  $(TSAN_DIR)/libs/$(t)/marco_$(t)_tests --gtest_brief=1 &&) true

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log $(ASAN_DIR) $(ASAN_DIR).configure.log \
	  $(GCC_DIR) $(GCC_DIR).configure.log $(TSAN_DIR) $(TSAN_DIR).configure.log
