# wedgebake: `make demo` and `make test` do all set-up on a fresh Debian 12 machine.
BUILD_DIR ?= build
OUT_DIR   ?= out
JOBS      ?= $(shell nproc)
PACKAGES  := $(shell grep -v '^\s*\#' .ci/debian-packages.txt)
SUDO      := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
LUTGEN    := $(BUILD_DIR)/lutgen/lutgen

MESHPREP  := $(BUILD_DIR)/meshprep/meshprep
WEDGEVIEW := $(BUILD_DIR)/viewer/wedgeview
NPM_TOOLS := $(BUILD_DIR)/npm/node_modules/gltf-validator/package.json
TESTDATA  := $(BUILD_DIR)/testdata/.ready
BLENDER_EXPORT := $(BUILD_DIR)/testdata-blender/blender_scene.glb

PREFIX    ?= /usr/local

.PHONY: deps tools testdata configure build install demo demo-lod test test-fast bench bench-lod sanitize-build sanitize fuzz format readme clean

# Installs only the packages that are missing; does nothing when all are present.
deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "wedgebake: installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

# The Khronos glTF validator, from the npm registry, for the asset tests.
tools: $(NPM_TOOLS)
$(NPM_TOOLS): tests/tools/package.json
	@command -v npm >/dev/null || DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq nodejs npm
	mkdir -p $(BUILD_DIR)/npm && cp tests/tools/package.json $(BUILD_DIR)/npm/
	cd $(BUILD_DIR)/npm && npm install --no-audit --no-fund --silent
	touch $@

# Real models from Debian's libcgal-demo, and files derived from them by gltfpack and Draco.
# A scene exported by Blender's own glTF exporter (Blender is installed from Debian here).
testdata: $(TESTDATA) $(BLENDER_EXPORT)
$(TESTDATA): tests/tools/make_testdata.sh tests/tools/off_to_obj.py tests/tools/scan_scene.py | deps
	tests/tools/make_testdata.sh $(BUILD_DIR)/testdata
$(BLENDER_EXPORT): tests/tools/make_blender_export.sh tests/tools/blender_scene.py \
  tests/tools/blender_addon_scene.py integrations/blender/wedgebake_gltf.py | deps
	tests/tools/make_blender_export.sh $(BUILD_DIR)/testdata-blender

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DWEDGE_WERROR=ON \
	  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The three tools into PREFIX/bin, and the asset reader's CMake package (find_package(wedgebake)).
install: build
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

# The main job on embedded defaults: every table kind baked and verified, the methods
# compared and drawn against the reference, the bench and shadow LOD (demo/run.sh).
demo: build $(TESTDATA)
	demo/run.sh $(BUILD_DIR) $(OUT_DIR)

# Shadow LOD alone: the dragon scan with --shadow-lod off and auto (demo/run.sh, lod).
demo-lod: build $(TESTDATA)
	demo/run.sh $(BUILD_DIR) $(OUT_DIR) lod

test: build tools testdata
	cd $(BUILD_DIR) && ctest --output-on-failure --no-tests=error -j $(JOBS)

# The unit tier alone (hermetic: no GL, no other program, no installed tool or data), for
# the edit-compile-test loop; labels in cmake/WedgeTests.cmake.
test-fast: build
	cd $(BUILD_DIR) && ctest --output-on-failure --no-tests=error -j $(JOBS) -L '^unit$$'

bench: build testdata
	$(BUILD_DIR)/bench/wedge_bench
	$(BUILD_DIR)/bench/meshprep_bench
	bench/asset_figures.sh $(MESHPREP) $(BUILD_DIR)/bench-assets
	bench/end_to_end.py $(MESHPREP) $(BUILD_DIR)/bench-assets
	bench/cache_rebuild.py $(MESHPREP) $(BUILD_DIR)/bench-assets/cache $(BUILD_DIR)/testdata/meshes/elephant.off
	$(MAKE) bench-lod

# Shadow LOD on the dense growth scene: 64 libcgal-demo lions under two lights (109k
# wedges), built with --shadow-lod off and auto, charted by wedgeview bench's growth chart.
LOD_ASSETS := $(BUILD_DIR)/bench-assets/lod
bench-lod: build testdata
	mkdir -p $(LOD_ASSETS) $(OUT_DIR)
	python3 tests/tools/scan_scene.py $(BUILD_DIR)/testdata/meshes/lion.off $(LOD_ASSETS)/lions.gltf \
	  --light-radius 0.5 --lights 2 --copies 64
	$(MESHPREP) build $(LOD_ASSETS)/lions.gltf -o $(LOD_ASSETS)/lions_off.glb -q
	$(MESHPREP) build $(LOD_ASSETS)/lions.gltf -o $(LOD_ASSETS)/lions_auto.glb --shadow-lod auto -v
	$(MESHPREP) build data/scenes/courtyard.gltf -o $(LOD_ASSETS)/courtyard.glb -q
	$(WEDGEVIEW) bench $(LOD_ASSETS)/courtyard.glb -o $(OUT_DIR)/bench_lod --size 160x120 --frames 1 \
	  --growth $(LOD_ASSETS)/lions_off.glb --growth-lod $(LOD_ASSETS)/lions_auto.glb \
	  --json $(OUT_DIR)/bench_lod/bench.json

# One clang build of everything with ASan and UBSan (WEDGE_FUZZ), the fuzz targets included.
SANITIZE_DIR := $(BUILD_DIR)-sanitize
FUZZ_TARGETS := asset_reader table_reader scene_reader cache_entry wedge_light
sanitize-build: deps
	@command -v clang++ >/dev/null || DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq clang libclang-rt-14-dev
	CC=clang CXX=clang++ cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWEDGE_FUZZ=ON \
	  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
	cmake --build $(SANITIZE_DIR) -j $(JOBS)

# The whole test suite under ASan and UBSan. Leak reports are off: Mesa's llvmpipe and
# EGL keep allocations for the life of the process.
sanitize: sanitize-build
	$(MAKE) tools testdata BUILD_DIR=$(SANITIZE_DIR)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure --no-tests=error -j $(JOBS)

# Runs every libFuzzer target for FUZZ_SECONDS each, from the corpus its replay test
# generates; new inputs that libFuzzer keeps stay in $(SANITIZE_DIR)/fuzz/TARGET, and a
# crashing input is written beside it as TARGET-crash-HASH (or -oom-, -leak-, -timeout-).
FUZZ_SECONDS ?= 60
fuzz: sanitize-build
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -R FuzzCorpus
	for target in $(FUZZ_TARGETS); do \
	  mkdir -p $(SANITIZE_DIR)/fuzz/$$target && \
	  cp $(SANITIZE_DIR)/tests/fuzz/$${target}_corpus/* $(SANITIZE_DIR)/fuzz/$$target/ && \
	  $(SANITIZE_DIR)/tests/fuzz/$${target}_fuzz -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 \
	    -timeout=10 -print_final_stats=1 -artifact_prefix=$(SANITIZE_DIR)/fuzz/$$target- \
	    $(SANITIZE_DIR)/fuzz/$$target || exit 1; \
	done

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

# Reruns every README example and rewrites the sample outputs shown under them.
readme: build
	tests/tools/readme_examples.py --update $(CURDIR) $(CURDIR)/$(BUILD_DIR) $(CURDIR)/$(BUILD_DIR)/readme

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(OUT_DIR)
