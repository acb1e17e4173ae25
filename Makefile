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

.PHONY: deps tools testdata configure build install demo demo-lod test bench bench-lod sanitize-build sanitize fuzz format readme clean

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

# The main job on embedded defaults: bake every table kind, verify them, compare the
# methods on the bundled square-occluder scene, and chart speed against accuracy.
demo: build $(TESTDATA)
	mkdir -p $(OUT_DIR)
	$(LUTGEN) bake sphere3d --param thesis -n 32 -o $(OUT_DIR)/sphere3d_thesis_32.exr
	$(LUTGEN) bake sphere3d --param angle-sorted -n 32 -o $(OUT_DIR)/sphere3d_angle-sorted_32.exr
	$(LUTGEN) bake ama4d --light disk --param endpoints -n 32 -o $(OUT_DIR)/ama4d_disk_32.exr
	$(LUTGEN) bake ama4d --light disk -n 8 -o $(OUT_DIR)/ama4d_sector-triangle_disk_8.exr
	$(LUTGEN) bake ama4d --light rect -n 8 -o $(OUT_DIR)/ama4d_sector-triangle_rect_8.exr
	cp data/textures/softbox.png $(OUT_DIR)/softbox.png
	$(LUTGEN) bake ama4d --light textured --texture $(OUT_DIR)/softbox.png --param endpoints -n 32 -o $(OUT_DIR)/ama4d_textured_32.exr
	$(LUTGEN) bake ama4d --light textured --texture $(OUT_DIR)/softbox.png -n 30 -o $(OUT_DIR)/ama4d_sector-triangle_textured_30.exr
	$(LUTGEN) bake atan2cube -n 64 -o $(OUT_DIR)/atan2cube_64.exr
	$(LUTGEN) verify $(OUT_DIR)/sphere3d_angle-sorted_32.exr --json $(OUT_DIR)/verify_angle-sorted_32.json
	$(LUTGEN) verify $(OUT_DIR)/sphere3d_thesis_32.exr --json $(OUT_DIR)/verify_thesis_32.json
	$(LUTGEN) verify $(OUT_DIR)/ama4d_textured_32.exr --json $(OUT_DIR)/verify_ama4d_textured_32.json
	$(LUTGEN) verify $(OUT_DIR)/ama4d_sector-triangle_textured_30.exr --max-error 0.00390625 \
	  --json $(OUT_DIR)/verify_ama4d_sector-triangle_textured_30.json
	$(LUTGEN) verify $(OUT_DIR)/atan2cube_64.exr --json $(OUT_DIR)/verify_atan2cube_64.json
	$(LUTGEN) fit --max-error 0.002 --texture $(OUT_DIR)/softbox.png -o $(OUT_DIR)/fit --json $(OUT_DIR)/fit.json
	$(LUTGEN) compare data/scenes/square_h2_r0.5.json --table $(OUT_DIR)/sphere3d_thesis_32.exr \
	  --table $(OUT_DIR)/sphere3d_angle-sorted_32.exr --table $(OUT_DIR)/ama4d_disk_32.exr \
	  --table $(OUT_DIR)/ama4d_sector-triangle_disk_8.exr \
	  --csv $(OUT_DIR)/compare_square.csv --json $(OUT_DIR)/compare_square.json
	$(LUTGEN) compare data/scenes/two_squares.json --csv $(OUT_DIR)/compare_two_squares.csv --json $(OUT_DIR)/compare_two_squares.json
	$(LUTGEN) compare data/scenes/l_prism_mesh.json --csv $(OUT_DIR)/compare_l_prism.csv --json $(OUT_DIR)/compare_l_prism.json
	$(LUTGEN) compare data/scenes/softbox_square.json --table $(OUT_DIR)/ama4d_sector-triangle_textured_30.exr \
	  --table $(OUT_DIR)/ama4d_textured_32.exr --max-error 0.01 \
	  --csv $(OUT_DIR)/compare_softbox_square.csv --json $(OUT_DIR)/compare_softbox_square.json
	$(LUTGEN) chart --texture $(OUT_DIR)/softbox.png -o $(OUT_DIR)/charts
	$(MESHPREP) build data/scenes/courtyard.gltf -o $(OUT_DIR)/assets --json $(OUT_DIR)/assets/courtyard.json
	$(MESHPREP) check $(OUT_DIR)/assets/courtyard.glb
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard.glb --method reference --samples 256 --size 480x360 \
	  --dump-visibility $(OUT_DIR)/view/reference_vis.exr --screenshot $(OUT_DIR)/view/reference.png --json $(OUT_DIR)/view/reference.json
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard.glb --method hard --size 480x360 --frames 20 \
	  --screenshot $(OUT_DIR)/view/hard.png --dump-visibility $(OUT_DIR)/view/hard_vis.exr \
	  --dump-position $(OUT_DIR)/view/position.exr --compare-to $(OUT_DIR)/view/reference_vis.exr \
	  --difference $(OUT_DIR)/view/hard_vs_reference.png --json $(OUT_DIR)/view/hard.json
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard.glb --method wedge-batched --size 480x360 --frames 20 \
	  --screenshot $(OUT_DIR)/view/wedge-batched.png --dump-visibility $(OUT_DIR)/view/wedge-batched_vis.exr \
	  --compare-to $(OUT_DIR)/view/reference_vis.exr --difference $(OUT_DIR)/view/wedge-batched_vs_reference.png \
	  --json $(OUT_DIR)/view/wedge-batched.json
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard.glb --method wedge-loop --size 480x360 --frames 20 \
	  --screenshot $(OUT_DIR)/view/wedge-loop.png --compare-to $(OUT_DIR)/view/reference_vis.exr \
	  --json $(OUT_DIR)/view/wedge-loop.json
	$(MESHPREP) build data/scenes/courtyard_softbox.gltf -o $(OUT_DIR)/assets --json $(OUT_DIR)/assets/courtyard_softbox.json
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard_softbox.glb --method reference --samples 256 --size 480x360 \
	  --dump-visibility $(OUT_DIR)/view/softbox_reference_vis.exr --screenshot $(OUT_DIR)/view/softbox_reference.png
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard_softbox.glb --method wedge-batched --size 480x360 --frames 20 \
	  --screenshot $(OUT_DIR)/view/softbox_wedge-batched.png --dump-visibility $(OUT_DIR)/view/softbox_wedge-batched_vis.exr \
	  --compare-to $(OUT_DIR)/view/softbox_reference_vis.exr --difference $(OUT_DIR)/view/softbox_wedge-batched_vs_reference.png \
	  --json $(OUT_DIR)/view/softbox_wedge-batched.json
	$(LUTGEN) fit --for $(OUT_DIR)/assets/courtyard_softbox.glb --max-error 0.004 -o $(OUT_DIR)/softbox_tables \
	  --json $(OUT_DIR)/softbox_tables.json
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard_softbox.glb --method wedge-batched --size 480x360 --frames 5 \
	  --tables $(OUT_DIR)/softbox_tables --screenshot $(OUT_DIR)/view/softbox_fitted_tables.png \
	  --compare-to $(OUT_DIR)/view/softbox_reference_vis.exr --json $(OUT_DIR)/view/softbox_fitted_tables.json
	$(MESHPREP) build data/scenes/growth.gltf -o $(OUT_DIR)/assets
	$(WEDGEVIEW) bench $(OUT_DIR)/assets/courtyard.glb -o $(OUT_DIR)/view/bench --tables $(OUT_DIR) \
	  --growth $(OUT_DIR)/assets/growth.glb --planar-texture data/textures/softbox.png --json $(OUT_DIR)/view/bench/bench.json
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/courtyard.glb --method wedge-fused --size 480x360 --frames 20 \
	  --screenshot $(OUT_DIR)/view/wedge-fused.png --compare-to $(OUT_DIR)/view/reference_vis.exr \
	  --difference $(OUT_DIR)/view/wedge-fused_vs_reference.png --json $(OUT_DIR)/view/wedge-fused.json
	$(MESHPREP) build data/scenes/colonnade.gltf -o $(OUT_DIR)/assets
	$(WEDGEVIEW) --headless $(OUT_DIR)/assets/colonnade.glb --method reference --samples 1024 --size 480x360 \
	  --dump-visibility $(OUT_DIR)/view/colonnade_reference_vis.exr --screenshot $(OUT_DIR)/view/colonnade_reference.png
	for method in wedge-batched wedge-fused; do \
	  $(WEDGEVIEW) --headless $(OUT_DIR)/assets/colonnade.glb --method $$method --size 480x360 --frames 5 \
	    --screenshot $(OUT_DIR)/view/colonnade_$$method.png --compare-to $(OUT_DIR)/view/colonnade_reference_vis.exr \
	    --difference $(OUT_DIR)/view/colonnade_$${method}_vs_reference.png \
	    --json $(OUT_DIR)/view/colonnade_$$method.json || exit 1; \
	done
	$(WEDGEVIEW) bench $(OUT_DIR)/assets/colonnade.glb -o $(OUT_DIR)/view/bench_colonnade --size 240x180 \
	  --frames 5 --truth-samples 2048 --json $(OUT_DIR)/view/bench_colonnade/bench.json
	$(MAKE) demo-lod
	@echo "wedgebake: demo outputs are in $(OUT_DIR)/"

# Shadow LOD (docs/shadow-lod.md): the libcgal-demo dragon on a floor under a 0.5 m light,
# built with --shadow-lod off and auto, each drawn by wedge-batched against one Embree
# reference (a proxy's render mesh is the full one, so one truth serves both), and auto
# against off. dragon_auto_own_error.png is the proxies' own error: the reference traced
# with them (--trace shadow) against the truth, apart from any method's. Each JSON gives
# its wedges and screen RMS.
LOD_DEMO := $(OUT_DIR)/shadow_lod
LOD_VIEW := --size 480x360 --camera 1.5,2.6,3.4,-0.7,0.5,-0.6
demo-lod: build $(TESTDATA)
	mkdir -p $(LOD_DEMO)
	for lod in off auto; do \
	  $(MESHPREP) build $(BUILD_DIR)/testdata/derived/dragon_scan.gltf -o $(LOD_DEMO)/dragon_$$lod.glb \
	    --shadow-lod $$lod --json $(LOD_DEMO)/dragon_$$lod.build.json -q || exit 1; \
	done
	$(WEDGEVIEW) --headless $(LOD_DEMO)/dragon_off.glb --method reference --samples 256 $(LOD_VIEW) \
	  --dump-visibility $(LOD_DEMO)/reference_vis.exr --screenshot $(LOD_DEMO)/reference.png
	for lod in off auto; do \
	  $(WEDGEVIEW) --headless $(LOD_DEMO)/dragon_$$lod.glb --method wedge-batched $(LOD_VIEW) --frames 5 \
	    --screenshot $(LOD_DEMO)/dragon_$$lod.png --compare-to $(LOD_DEMO)/reference_vis.exr \
	    --difference $(LOD_DEMO)/dragon_$${lod}_vs_reference.png --dump-visibility $(LOD_DEMO)/dragon_$${lod}_vis.exr \
	    --json $(LOD_DEMO)/dragon_$$lod.json || exit 1; \
	done
	$(WEDGEVIEW) --headless $(LOD_DEMO)/dragon_auto.glb --method wedge-batched $(LOD_VIEW) --frames 1 \
	  --compare-to $(LOD_DEMO)/dragon_off_vis.exr --difference $(LOD_DEMO)/dragon_auto_vs_off.png \
	  --json $(LOD_DEMO)/dragon_auto_vs_off.json
	$(WEDGEVIEW) --headless $(LOD_DEMO)/dragon_auto.glb --method reference --samples 256 --trace shadow \
	  $(LOD_VIEW) --compare-to $(LOD_DEMO)/reference_vis.exr --difference $(LOD_DEMO)/dragon_auto_own_error.png \
	  --json $(LOD_DEMO)/dragon_auto_own_error.json

test: build tools testdata
	cd $(BUILD_DIR) && ctest --output-on-failure --no-tests=error -j $(JOBS)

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
