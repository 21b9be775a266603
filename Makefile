# knotbench: `make demo` and `make test` are all a fresh Debian 12 machine needs.

BUILD    ?= build
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
OUT      ?= out
KNOTBENCH = $(BUILD)/knotbench

# Every Debian package the build, the demo and the tests use.
PACKAGES := cmake g++ make pkg-config \
  libeigen3-dev libcgal-dev libboost-dev libboost-graph-dev libgmp-dev libmpfr-dev \
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri \
  libassimp-dev libpng-dev libfreetype-dev fonts-dejavu-core \
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libreadline-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libxml2-dev nlohmann-json3-dev chromium

# What `make fuzz` adds: clang with libFuzzer (docs/reliability.md).
FUZZ_PACKAGES := clang libclang-rt-14-dev
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := codes table script repl
DEPS ?= $(PACKAGES)

.PHONY: all deps configure build demo docs-images docs-report test asan bench fuzz clean format

all: build

# Installs what is missing, with apt; idempotent, runs apt-get update only when needed.
deps:
	@missing=""; \
	for p in $(DEPS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "knotbench: all $(words $(DEPS)) packages are installed"; exit 0; fi; \
	echo "knotbench: installing missing packages:$$missing"; \
	SUDO=""; if [ "$$(id -u)" -ne 0 ]; then \
	  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else \
	    echo "knotbench: error: packages missing ($$missing) and not root; run 'make deps' as root" >&2; exit 1; fi; fi; \
	if ! $$SUDO apt-get update -qq || ! DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; then \
	  echo "knotbench: error: could not install:$$missing (is apt reachable? are you root?)" >&2; exit 1; fi

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Renders the bundled demo into $(OUT)/, including the paper's figures (assets/scripts/*.kb).
demo: build
	@mkdir -p $(OUT)
	@$(KNOTBENCH) info overhand > $(OUT)/overhand.txt
	@$(KNOTBENCH) info figure-eight > $(OUT)/figure-eight.txt
	@$(KNOTBENCH) info double-coin > $(OUT)/double-coin.txt
	@$(KNOTBENCH) info double-coin --json > $(OUT)/double-coin.json
	@$(KNOTBENCH) analyze double-coin --layout paper --json > $(OUT)/double-coin-analyze.json
	@$(KNOTBENCH) weave double-coin > $(OUT)/double-coin-weave.txt
	@$(KNOTBENCH) motion overhand --motion fold-sliding -o $(OUT)/overhand-fold-sliding.json
	@$(KNOTBENCH) motion double-coin --motion weave -o $(OUT)/double-coin-weave-motion.json
	@$(KNOTBENCH) motion 7_1 --motion untangle -o $(OUT)/7_1-untangle.json
	@for s in assets/scripts/*.kb; do $(KNOTBENCH) run $$s --out $(OUT) || exit 1; done
	@cat $(OUT)/overhand.txt
	@echo "knotbench: demo written to $(OUT)/"

# The README's gallery and the figures of docs/weaving.md, rendered by assets/scripts/ into
# $(OUT)/ and copied into docs/images/ (OUT/path:docs/images name); everything that
# assets/scripts/fig13_16_weaving.kb and weaving_catalog.kb write to $(OUT)/weaving/ goes to
# docs/images/weaving/, and the tying keyframes of assets/scripts/gallery.kb ($(OUT)/gallery/)
# to docs/images/gallery/ (docs/gallery.md). Rendering is deterministic: an unchanged figure
# is copied byte for byte.
DOCS_IMAGES := fig1/fig1b_double_coin.png:fig1b_double_coin.png fig1/fig1c_overhand.png:fig1c_overhand.png \
  fig2/fig2a_shoelace.png:fig2a_shoelace.png fig2/overhand_cells.png:overhand_cells.png \
  fig1/double_coin_diagram_and_lift.png:double_coin_diagram_and_lift.png \
  fig1/figure_eight_lift_from_above.png:figure_eight_lift_from_above.png \
  construction/fig3_exterior_crossings.png:fig3_exterior_crossings.png \
  construction/fig5_interior_crossings.png:fig5_interior_crossings.png \
  construction/fig6_final_diagram.png:fig6_final_diagram.png \
  construction/fig6_lift_from_above.png:fig6_lift_from_above.png

# Regenerates docs/images/ (the README gallery and docs/weaving.md) from assets/scripts/.
docs-images: build
	@rm -rf $(OUT)/weaving $(OUT)/gallery
	@mkdir -p $(OUT) docs/images/weaving docs/images/gallery
	@for s in assets/scripts/fig*.kb assets/scripts/weaving_catalog.kb assets/scripts/gallery.kb; do \
	  $(KNOTBENCH) run $$s --out $(OUT) >/dev/null || exit 1; done
	@for p in $(DOCS_IMAGES); do cp $(OUT)/$${p%%:*} docs/images/$${p##*:} || exit 1; done
	@cp $(OUT)/weaving/*.png docs/images/weaving/
	@cp $(OUT)/gallery/*.png docs/images/gallery/
	@echo "knotbench: docs/images/ rendered afresh from assets/scripts/"

# Headless Chromium as this project starts it (the report test and docs-report): no sandbox,
# GPU, QUIC, first-run or background networking, and a fresh profile.
CHROMIUM = chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync

# The screenshot of knotbench test's HTML report in docs/cli.md: tests/scripts/overhand_views.kb
# with its camera turned by 5 degrees, so that two of its goldens fail, beside a passing script.
docs-report: build
	@rm -rf $(OUT)/report-demo && mkdir -p $(OUT)/report-demo/scripts
	@cp -r tests/scripts/include tests/scripts/figure_eight_style.kb $(OUT)/report-demo/scripts/
	@sed 's/camera orbit=-55/camera orbit=-50/' tests/scripts/overhand_views.kb > $(OUT)/report-demo/scripts/overhand_views.kb
	@$(KNOTBENCH) test $(OUT)/report-demo/scripts/overhand_views.kb $(OUT)/report-demo/scripts/figure_eight_style.kb \
	  --golden-dir tests/golden --out $(OUT)/report-demo/out --report $(OUT)/report-demo/report.html; test $$? -eq 1
	@profile=$$(mktemp -d) && $(CHROMIUM) --user-data-dir=$$profile --window-size=1280,1500 \
	  --screenshot=$(CURDIR)/docs/images/test_report.png file://$(CURDIR)/$(OUT)/report-demo/report.html 2>/dev/null; \
	  rc=$$?; rm -rf $$profile; exit $$rc
	@echo "knotbench: docs/images/test_report.png shot from $(OUT)/report-demo/report.html"

# The whole suite, including tests/scripts run through `knotbench test` (ctest's golden_scripts,
# with its JUnit and HTML reports in $(BUILD)/tests/).
test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The whole suite under AddressSanitizer + UBSan, in its own build folder (no benchmarks:
# ctest does not run them).
asan:
	@$(MAKE) test BUILD=build-asan CMAKE_FLAGS="-DKNOT_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNOT_BUILD_BENCH=OFF"

# Fuzzes each target of tests/fuzz for FUZZ_SECONDS with libFuzzer, ASan and UBSan, in
# build-fuzz/ (clang). New inputs go to build-fuzz/corpus/NAME; the seed corpus in
# tests/fuzz/corpus/NAME is read, never written.
fuzz:
	@$(MAKE) --no-print-directory deps DEPS="$(PACKAGES) $(FUZZ_PACKAGES)"
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNOT_FUZZ=ON \
	  -DKNOT_BUILD_TESTS=OFF -DKNOT_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-fuzz -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	@for t in $(FUZZ_TARGETS); do mkdir -p build-fuzz/corpus/$$t; \
	  echo "knotbench: fuzzing $$t for $(FUZZ_SECONDS) s"; \
	  build-fuzz/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 \
	    -rss_limit_mb=2048 -print_final_stats=1 build-fuzz/corpus/$$t tests/fuzz/corpus/$$t || exit 1; done

bench: build
	@for b in $(BUILD)/tests/bench/*_bench; do [ -x "$$b" ] && $$b; done; true

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD) build-asan build-fuzz $(OUT)
