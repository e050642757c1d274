# cmbg — top-level Makefile (GNU make; no CMake needed).
#
#   make                 build/libcmbg.a and build/cmbg
#   make test            build and run the doctest suite (installs doctest-dev if it can)
#   make bench           build and run the benchmarks, one table
#   make test-browser    open the HTML teaching report in headless Chromium
#   make demo            reconstruct the bundled stack fixtures/demo.cnt (mesh, picture, check)
#   make check-noexcept  compile the library with -fno-exceptions -fno-rtti
#   make check-install   compile docs/embed_example.cpp against a staged install (pkg-config)
#   make install PREFIX=/usr/local DESTDIR=
#   make clean
#
# Knobs: CXX=clang++, SANITIZE=1 (address + undefined), BUILD=dir, OPT=-O2.

CXX      ?= g++
BUILD    ?= build
OPT      ?= -O2
PREFIX   ?= /usr/local
DESTDIR  ?=
VERSION  := 0.1.0

WARN     := -Wall -Wextra -Wpedantic -Werror
# -ffp-contract=off: the exact predicates' error-free transformations must not
# be fused into FMAs by the compiler (see src/predicates.cpp).
CXXFLAGS_BASE := -std=c++17 $(OPT) -g $(WARN) -ffp-contract=off -Iinclude -MMD -MP
ifeq ($(SANITIZE),1)
  CXXFLAGS_BASE += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
  LDFLAGS_BASE  += -fsanitize=address,undefined
endif
CXXFLAGS ?=
LDFLAGS  ?=
ALL_CXXFLAGS := $(CXXFLAGS_BASE) $(CXXFLAGS)
ALL_LDFLAGS  := $(LDFLAGS_BASE) $(LDFLAGS) -pthread

LIB_SRC   := $(sort $(wildcard src/*.cpp))
CLI_SRC   := $(sort $(wildcard src/cli/*.cpp))
TEST_SRC  := $(sort $(wildcard test/*.cpp))
BENCH_SRC := $(sort $(wildcard bench/bench_*.cpp))
# Oracles: slow first versions kept to check the fast ones against (tests and
# benches link them; the library does not carry them).
ORACLE_SRC := $(sort $(wildcard test/oracle/*.cpp))

LIB_OBJ   := $(LIB_SRC:%.cpp=$(BUILD)/obj/%.o)
CLI_OBJ   := $(CLI_SRC:%.cpp=$(BUILD)/obj/%.o)
TEST_OBJ  := $(TEST_SRC:%.cpp=$(BUILD)/obj/%.o)
ORACLE_OBJ := $(ORACLE_SRC:%.cpp=$(BUILD)/obj/%.o)
BENCH_BIN := $(BENCH_SRC:bench/%.cpp=$(BUILD)/bench/%)

LIB := $(BUILD)/libcmbg.a
CLI := $(BUILD)/cmbg
TESTBIN := $(BUILD)/cmbg_tests
ORACLE_LIB := $(BUILD)/liboracle.a

DOCTEST_HEADER ?= /usr/include/doctest/doctest.h

.PHONY: all test test-browser bench demo check-noexcept check-install install clean doctest
all: $(LIB) $(CLI)

$(BUILD)/obj/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

$(ORACLE_LIB): $(ORACLE_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

$(CLI): $(CLI_OBJ) $(LIB)
	$(CXX) $(CLI_OBJ) $(LIB) $(ALL_LDFLAGS) -o $@

# doctest comes from Debian's doctest-dev; never vendored.
doctest:
	@if [ ! -f $(DOCTEST_HEADER) ]; then \
	  echo "doctest header not found at $(DOCTEST_HEADER); trying: apt-get install -y doctest-dev"; \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get install -y -qq doctest-dev >/dev/null 2>&1 || \
	     (apt-get update -qq >/dev/null 2>&1 && apt-get install -y -qq doctest-dev >/dev/null 2>&1)) || true; \
	  fi; \
	  if [ ! -f $(DOCTEST_HEADER) ]; then \
	    echo "error: doctest is missing. Install Debian's package:  sudo apt-get install doctest-dev"; \
	    echo "       (or point DOCTEST_HEADER=/path/to/doctest.h at a copy)"; exit 1; \
	  fi; \
	fi

$(TEST_OBJ): | doctest
$(TESTBIN): $(TEST_OBJ) $(ORACLE_LIB) $(LIB)
	$(CXX) $(TEST_OBJ) $(ORACLE_LIB) $(LIB) $(ALL_LDFLAGS) -o $@

# TEST_ARGS passes doctest options, e.g. make test TEST_ARGS='-ts=clip'.
# The DICOM tests read two real RT-STRUCT samples fetched (not installed, not
# committed) by test/fetch_dicom_samples.sh; they skip when it cannot.
CMBG_DICOM_SAMPLES ?= $(HOME)/.cache/cmbg-samples
test: $(TESTBIN) $(CLI)
	@sh test/fetch_dicom_samples.sh "$(CMBG_DICOM_SAMPLES)"
	CMBG_DICOM_SAMPLES="$(CMBG_DICOM_SAMPLES)" CMBG_CLI=$(CLI) $(TESTBIN) $(TEST_ARGS)

$(BUILD)/bench/%: bench/%.cpp $(ORACLE_LIB) $(LIB) bench/bench_util.hpp
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) -O3 -DNDEBUG $< $(ORACLE_LIB) $(LIB) $(ALL_LDFLAGS) -o $@

bench: $(BENCH_BIN)
	@printf '| stage | case | n | metric | value | note |\n|---|---|---|---|---|---|\n'
	@for b in $(BENCH_BIN); do $$b || exit 1; done

# The teaching report opened in headless Chromium (test/browser/run.sh
# installs Debian's chromium when it can, else skips with a message).
test-browser: $(CLI)
	BUILD=$(BUILD) bash test/browser/run.sh

# The main job on the bundled stack: reconstruct it, write the mesh and a
# picture, print the B-Rep check (exit status 0 only for a valid solid).
demo: $(CLI)
	@mkdir -p $(BUILD)/demo
	$(CLI) info fixtures/demo.cnt
	$(CLI) reconstruct fixtures/demo.cnt -o $(BUILD)/demo/demo.obj --report $(BUILD)/demo/report.json --png $(BUILD)/demo/demo.png --html $(BUILD)/demo/report.html
	$(CLI) check $(BUILD)/demo/demo.obj

# The library must compile for embedders who build without exceptions or RTTI.
check-noexcept:
	$(MAKE) BUILD=$(BUILD)/noexcept CXXFLAGS="-fno-exceptions -fno-rtti" $(BUILD)/noexcept/libcmbg.a $(BUILD)/noexcept/cmbg

install: all
	install -d $(DESTDIR)$(PREFIX)/include/cmbg $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/bin
	install -m 644 include/cmbg/*.hpp $(DESTDIR)$(PREFIX)/include/cmbg/
	install -m 644 $(LIB) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(CLI) $(DESTDIR)$(PREFIX)/bin/
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(VERSION)|g' cmbg.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/cmbg.pc

# The embedding example of docs/ compiled against a staged `make install`
# through pkg-config, then run: what a user of the installed library does.
check-install: all
	rm -rf $(BUILD)/stage
	$(MAKE) install DESTDIR=$(CURDIR)/$(BUILD)/stage PREFIX=/usr
	PKG_CONFIG_SYSROOT_DIR=$(CURDIR)/$(BUILD)/stage PKG_CONFIG_LIBDIR=$(CURDIR)/$(BUILD)/stage/usr/lib/pkgconfig \
	  sh -c '$(CXX) -std=c++17 docs/embed_example.cpp $$(pkg-config --cflags --libs cmbg) -pthread -o $(BUILD)/embed_example'
	$(BUILD)/embed_example

clean:
	rm -rf build build-*

# --- fuzzing (issue 9) --------------------------------------------------------
# make fuzz: builds every fuzz/fuzz_<name>.cpp as a libFuzzer binary
# build-fuzz/fuzz_<name> (clang++, -fsanitize=fuzzer,address,undefined; the
# library is rebuilt with the same instrumentation) and runs each for
# FUZZ_SECONDS with the seeds of fixtures/fuzz/<name>/ (new inputs go to
# build-fuzz/corpus/<name>/, crashes to build-fuzz/findings/). The libFuzzer
# runtime is Debian's libclang-rt-14-dev; installed when missing and possible.
FUZZ_CXX     ?= clang++
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_FLAGS   := -std=c++17 -O1 -g $(WARN) -ffp-contract=off -Iinclude -fno-omit-frame-pointer \
                -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_SRC     := $(sort $(wildcard fuzz/fuzz_*.cpp))
FUZZ_BIN     := $(FUZZ_SRC:fuzz/%.cpp=$(FUZZ_BUILD)/%)
FUZZ_LIB_OBJ := $(LIB_SRC:%.cpp=$(FUZZ_BUILD)/obj/%.o)

.PHONY: fuzz fuzz-build fuzz-runtime
fuzz-runtime:
	@mkdir -p $(FUZZ_BUILD)
	@printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' > $(FUZZ_BUILD)/probe.cpp
	@if ! $(FUZZ_CXX) -fsanitize=fuzzer $(FUZZ_BUILD)/probe.cpp -o $(FUZZ_BUILD)/probe >/dev/null 2>&1; then \
	  echo "libFuzzer runtime missing; trying: apt-get install -y libclang-rt-14-dev"; \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get install -y -qq libclang-rt-14-dev >/dev/null 2>&1 || \
	     (apt-get update -qq >/dev/null 2>&1 && apt-get install -y -qq libclang-rt-14-dev >/dev/null 2>&1)) || true; \
	  fi; \
	  if ! $(FUZZ_CXX) -fsanitize=fuzzer $(FUZZ_BUILD)/probe.cpp -o $(FUZZ_BUILD)/probe >/dev/null 2>&1; then \
	    echo "error: cannot link -fsanitize=fuzzer. Install:  sudo apt-get install clang-14 libclang-rt-14-dev"; exit 1; \
	  fi; \
	fi

$(FUZZ_BUILD)/obj/%.o: %.cpp | fuzz-runtime
	@mkdir -p $(dir $@)
	$(FUZZ_CXX) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link -MMD -MP -c $< -o $@

$(FUZZ_BUILD)/libcmbg_fuzz.a: $(FUZZ_LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

$(FUZZ_BUILD)/fuzz_%: fuzz/fuzz_%.cpp fuzz/fuzz_util.hpp $(FUZZ_BUILD)/libcmbg_fuzz.a
	$(FUZZ_CXX) $(FUZZ_FLAGS) -fsanitize=fuzzer $< $(FUZZ_BUILD)/libcmbg_fuzz.a -pthread -o $@

fuzz-build: $(FUZZ_BIN)

fuzz: fuzz-build
	@mkdir -p $(FUZZ_BUILD)/findings
	@for b in $(FUZZ_BIN); do n=$$(basename $$b); n=$${n#fuzz_}; \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$n fixtures/fuzz/$$n; \
	  echo "== fuzz $$n for $(FUZZ_SECONDS) s"; \
	  $$b -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	      -artifact_prefix=$(FUZZ_BUILD)/findings/$$n- $(FUZZ_BUILD)/corpus/$$n fixtures/fuzz/$$n || exit 1; \
	done

-include $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(TEST_OBJ:.o=.d) $(ORACLE_OBJ:.o=.d) $(FUZZ_LIB_OBJ:.o=.d) $(BENCH_BIN:=.d)
