# SPDX-License-Identifier: BSD-3-Clause
# The README's two commands:
#   make run    install missing Debian packages, build, and run the main job on the default map
#   make test   the same set-up, then every test (ctest)
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
MARCO := $(BUILD_DIR)/apps/marco/marco

.PHONY: all deps configure build run test clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMARCO_WERROR=ON $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log \
	  || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(MARCO) map info maps/office/office.map
	$(MARCO) map render maps/office/office.map --out $(BUILD_DIR)/office.png
	@echo "The default map (maps/office) is drawn in $(abspath $(BUILD_DIR))/office.png"
	$(MARCO) run share/missions/office_follow.ini --quiet --report $(BUILD_DIR)/office_follow.json \
	  --image $(BUILD_DIR)/office_follow.png
	@echo "A mission across it: $(abspath $(BUILD_DIR))/office_follow.png and .json"

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
