# libsampling: the library (C11, libc + libm only), four tools, tests, man pages.
# Conventions: PREFIX, DESTDIR, CFLAGS, CPPFLAGS, LDFLAGS honoured; quiet unless V=1.

# The version has one source, include/sampling.h (SMP_VERSION_MAJOR, _MINOR,
# _PATCH); the shared library's soname carries the major number.
smp_version_part = $(shell sed -n 's/^\#define SMP_VERSION_$(1)  *\([0-9][0-9]*\).*/\1/p' include/sampling.h)
VERSION_MAJOR := $(call smp_version_part,MAJOR)
VERSION_MINOR := $(call smp_version_part,MINOR)
VERSION_PATCH := $(call smp_version_part,PATCH)
VERSION    := $(VERSION_MAJOR).$(VERSION_MINOR).$(VERSION_PATCH)
ifneq ($(words $(VERSION_MAJOR) $(VERSION_MINOR) $(VERSION_PATCH)),3)
  $(error include/sampling.h: SMP_VERSION_MAJOR, _MINOR and _PATCH not found)
endif
PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
MANDIR     ?= $(PREFIX)/share/man
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig

CC      ?= cc
AR      ?= ar
CFLAGS  ?= -O2 -g
WARN    := -std=c11 -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
DEPFLAGS = -MMD -MP
BASECPPFLAGS := -D_POSIX_C_SOURCE=200809L -Iinclude
# Sanitized build: make test SANITIZE=1 (ASan + UBSan), objects kept apart.
ifeq ($(SANITIZE),1)
  SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
  BUILD    := build/san
else
  SANFLAGS :=
  BUILD    := build/rel
endif
# make BUILD=DIR ...: a build of its own in DIR (library and tools too), e.g.
# the -O0 build of the determinism test: make BUILD=build/o0 CFLAGS=-O0 tools.
ifeq ($(origin BUILD),command line)
  SEPARATE := 1
endif
# No fused multiply-add contraction, whatever the compiler's default (clang
# contracts where the target has FMA): the same bits on every platform.
FPFLAGS := -ffp-contract=off
ALL_CFLAGS  = $(WARN) $(CFLAGS) $(FPFLAGS) $(SANFLAGS)
ALL_CPPFLAGS = $(BASECPPFLAGS) $(CPPFLAGS)

ifeq ($(V),1)
  Q :=
  say = @:
else
  Q := @
  say = @printf '  %-6s %s\n'
endif

# Optional dependencies of the tools (not of the library).
EXR_CFLAGS := $(shell pkg-config --cflags-only-I OpenEXR 2>/dev/null || echo -I/usr/include/OpenEXR)
EXR_LIBS   := -lOpenEXRCore
PNG_CFLAGS := $(shell pkg-config --cflags libpng 2>/dev/null)
PNG_LIBS   := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng16)
CMOCKA_LIBS := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)

# The library: one folder per module of include/sampling/.  lib/core, at the
# bottom, holds the sampler object and the internals every module shares;
# lib/registry, at the top, the look-up by name over every family built.
LIB_MODULES := core warp sequence stratified discrepancy optimize filter spectrum pixel
LIB_SRC    := $(sort $(foreach m,$(LIB_MODULES) registry,$(wildcard lib/$(m)/*.c lib/$(m)/*/*.c)))
# Build switches for small static links (libsampling(3), SIZE), zstd-style,
# in a build of their own so that lib/libsampling.a stays the full library:
#   make BUILD=build/small LIB_MODULES="core sequence" SMP_SOBOL_DIMS=1024 lib
# LIB_MODULES: the modules built (core and registry always); the registry lists no
# family of a module left out (-DSMP_NO_<MODULE>).  SMP_SOBOL_DIMS: the
# dimensions of the Sobol' table, 2 .. 21201 (default all); sobol's max_dims.
SMP_ALL_MODULES := core warp sequence stratified discrepancy optimize filter spectrum pixel
ifneq ($(filter-out $(SMP_ALL_MODULES),$(LIB_MODULES)),)
  $(error LIB_MODULES: unknown module(s) $(filter-out $(SMP_ALL_MODULES),$(LIB_MODULES)) (modules: $(SMP_ALL_MODULES)))
endif
ifeq ($(filter core,$(LIB_MODULES)),)
  $(error LIB_MODULES: core is part of every build)
endif
# lib/pixel draws on the sequences, the stratified patterns and the filters.
ifneq ($(filter pixel,$(LIB_MODULES)),)
  ifneq ($(words $(filter sequence stratified filter,$(LIB_MODULES))),3)
    $(error LIB_MODULES: pixel needs sequence, stratified and filter)
  endif
endif
SMP_SWITCHES := $(foreach m,$(filter-out $(LIB_MODULES),$(SMP_ALL_MODULES)),-DSMP_NO_$(shell echo $(m) | tr a-z A-Z))
ifneq ($(origin SMP_SOBOL_DIMS),undefined)
  ifneq ($(shell echo '$(SMP_SOBOL_DIMS)' | grep -Ex '[0-9]+'),$(SMP_SOBOL_DIMS))
    $(error SMP_SOBOL_DIMS: a number of dimensions, 2 .. 21201)
  endif
  SMP_SWITCHES += -DSMP_SOBOL_DIMS=$(SMP_SOBOL_DIMS)
endif
ifneq ($(SMP_SWITCHES)$(origin LIB_MODULES),file)
  ifneq ($(SEPARATE),1)
    $(error LIB_MODULES and SMP_SOBOL_DIMS need a build of their own: make BUILD=DIR ... lib)
  endif
endif
LIB_OBJ    := $(LIB_SRC:%.c=$(BUILD)/%.o)
LIBDIR_B   := $(if $(filter 1,$(SANITIZE) $(SEPARATE)),$(BUILD),lib)
LIBA       := $(LIBDIR_B)/libsampling.a
# The shared library: libsampling.so.MAJOR.MINOR.PATCH, soname
# libsampling.so.MAJOR, and the links libsampling.so.MAJOR and libsampling.so.
SONAME     := libsampling.so.$(VERSION_MAJOR)
SOFILE     := libsampling.so.$(VERSION)
LIBSO      := $(LIBDIR_B)/$(SOFILE)
LIBSO_LINKS := $(LIBDIR_B)/$(SONAME) $(LIBDIR_B)/libsampling.so
# One object set for both: position independent (as PIE, Debian's default for
# the tools, already is), every symbol hidden but the public API (the headers
# say so with #pragma GCC visibility), no interposition of the library's own
# calls.  The static archive's symbols keep the prefixes smp_ and smpi_.
LIB_PICFLAGS := -fPIC -fvisibility=hidden -fno-semantic-interposition
# The .so exports smp_* only (lib/libsampling.map), binds its own calls to
# itself, and has every undefined symbol resolved by libc and libm (not with
# the sanitizers, whose run-time comes with the executable).
LIBSO_MAP  := lib/libsampling.map
LIBSO_LDFLAGS := -shared -Wl,-soname,$(SONAME) -Wl,--version-script,$(LIBSO_MAP) \
  -Wl,-Bsymbolic-functions $(if $(SANFLAGS),,-Wl,-z,defs)

# The tools' own code, one small archive per concern; each tool links only
# the archives it uses (sampgen and discrep need no libpng).
TOOL_PARTS := common exr pointio imageio scene render
TOOLS      := $(patsubst tools/%.c,%,$(sort $(wildcard tools/*.c)))
BINDIR_B   := $(if $(filter 1,$(SANITIZE) $(SEPARATE)),$(BUILD)/bin,bin)
TOOL_BIN   := $(TOOLS:%=$(BINDIR_B)/%)
part_src    = $(sort $(wildcard tools/$(1)/*.c))
part_lib    = $(BUILD)/tools/lib$(1).a
COMMON_SRC := $(foreach p,$(TOOL_PARTS),$(call part_src,$(p)))
COMMON_OBJ := $(COMMON_SRC:%.c=$(BUILD)/%.o)
ALL_PARTS_A := $(foreach p,render scene imageio pointio exr common,$(call part_lib,$(p)))
# What each tool links, in link order, and the system libraries those need.
PARTS_sampgen  := pointio exr common
PARTS_discrep  := pointio exr common
PARTS_spectrum := imageio pointio exr common
PARTS_recon    := render scene imageio pointio exr common
SYS_LIBS_exr     := $(EXR_LIBS)
SYS_LIBS_imageio := $(PNG_LIBS)
tool_sys_libs   = $(sort $(foreach p,$(PARTS_$(1)),$(SYS_LIBS_$(p)))) -lm -lpthread
TOOL_LIBS  := $(EXR_LIBS) $(PNG_LIBS) -lm -lpthread

TEST_SRC   := $(sort $(wildcard tests/test_*.c))
TEST_BIN   := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
TEST_SUPPORT_SRC := $(sort $(wildcard tests/support/*.c))
TEST_SUPPORT_OBJ := $(TEST_SUPPORT_SRC:%.c=$(BUILD)/%.o)

MAN_PAGES  := $(sort $(wildcard man/*.1 man/*.3))

.PHONY: all lib tools test check test-valgrind test-determinism deps demo bench bench-deps bench-bin install uninstall clean man-lint FORCE fuzz fuzz-bin
all: lib tools

lib: $(LIBA) $(LIBSO) $(LIBSO_LINKS)
tools: $(TOOL_BIN)

$(LIBA): $(LIB_OBJ)
	$(say) AR $@
	$(Q)mkdir -p $(dir $@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(LIBSO): $(LIB_OBJ) $(LIBSO_MAP)
	$(say) LD $@
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) $(LDFLAGS) $(LIBSO_LDFLAGS) $(LIB_OBJ) -lm -o $@

$(LIBDIR_B)/$(SONAME) $(LIBDIR_B)/libsampling.so: $(LIBSO)
	$(say) LN $@
	$(Q)ln -sf $(SOFILE) $@

# The library: libc and libm only; its modules include each other's internal
# headers as "module/name.h" (-Ilib), the public ones as "sampling.h".
$(BUILD)/lib/%.o: lib/%.c
	$(say) CC $<
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CPPFLAGS) $(SMP_SWITCHES) -Ilib $(ALL_CFLAGS) $(LIB_PICFLAGS) $(DEPFLAGS) -c $< -o $@

TOOL_CPPFLAGS = $(ALL_CPPFLAGS) -Itools $(EXR_CFLAGS) $(PNG_CFLAGS)
$(BUILD)/tools/%.o: tools/%.c
	$(say) CC $<
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CPPFLAGS) $(ALL_CFLAGS) $(DEPFLAGS) -c $< -o $@

define tool_part_rule
$(call part_lib,$(1)): $(patsubst %.c,$(BUILD)/%.o,$(call part_src,$(1)))
	$$(say) AR $$@
	$$(Q)mkdir -p $$(dir $$@)
	$$(Q)rm -f $$@ && $$(AR) rcs $$@ $$^
endef
$(foreach p,$(TOOL_PARTS),$(eval $(call tool_part_rule,$(p))))

define tool_rule
$(BINDIR_B)/$(1): $(BUILD)/tools/$(1).o $(foreach p,$(PARTS_$(1)),$(call part_lib,$(p))) $(LIBA)
	$$(say) LD $$@
	$$(Q)mkdir -p $$(dir $$@)
	$$(Q)$$(CC) $$(ALL_CFLAGS) $$(LDFLAGS) $$^ $(call tool_sys_libs,$(1)) -o $$@
endef
$(foreach t,$(TOOLS),$(eval $(call tool_rule,$(t))))

$(BUILD)/tests/%.o: tests/%.c
	$(say) CC $<
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CPPFLAGS) -Ilib -Itests/support $(ALL_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/tests/test_%: $(BUILD)/tests/test_%.o $(TEST_SUPPORT_OBJ) $(ALL_PARTS_A) $(LIBA)
	$(say) LD $@
	$(Q)$(CC) $(ALL_CFLAGS) $(LDFLAGS) $(TEST_LDFLAGS_$*) $^ $(CMOCKA_LIBS) $(TOOL_LIBS) -o $@
# The allocation-failure harness: every allocator call of the objects linked
# (the library's) goes through the test's wrappers (tests/test_alloc_fail.c).
TEST_LDFLAGS_alloc_fail := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign,--wrap=free

# Tests: every cmocka binary and every check is a target of its own, a log
# in $(BUILD)/tests (tests/run-one.sh: the output and the exit status, never
# a make error), so make -j test runs them side by side; then
# tests/summary.sh prints them in a fixed order (the failing logs whole) and
# the closing line "make test: N passed, M failed", exit status 1 on a
# failure.  The logs are made again on every make test (FORCE); the slowest
# start first, so that make -j ends sooner.
TEST_SLOW  := $(addprefix $(BUILD)/tests/,test_strat_bestcandidate test_discrepancy_l2 \
  test_filter test_format_double test_stress_discrepancy_million test_stress_discrepancy \
  test_stress_sequences test_recon test_spectrum)
TEST_ORDER := $(filter $(TEST_BIN),$(TEST_SLOW)) $(filter-out $(TEST_SLOW),$(TEST_BIN))
TEST_LOG   := $(TEST_BIN:=.log)
CHECKS     := man-lint man-examples determinism install-check exported-symbols layout size
CHECK_LOG  := $(CHECKS:%=$(BUILD)/tests/check-%.log)
TEST_ENV    = SAMPLING_BIN=$(abspath $(BINDIR_B)) $(if $(filter 1,$(SANITIZE)),SAMPLING_SANITIZE=1)
RUN_CHECK   = sh tests/run-one.sh check $(1) $@

test check: deps $(TEST_BIN) $(TOOL_BIN) $(BUILD)/tests/check-determinism.log $(TEST_ORDER:=.log) $(CHECK_LOG)
	$(Q)sh tests/summary.sh $(TEST_LOG) $(CHECK_LOG)

$(BUILD)/tests/test_%.log: $(BUILD)/tests/test_% $(TOOL_BIN) FORCE
	$(Q)$(TEST_ENV) sh tests/run-one.sh cmocka $@ $<

$(BUILD)/tests/check-man-lint.log: FORCE
	$(Q)$(call RUN_CHECK,man-lint) $(MAKE) --no-print-directory -s man-lint
# Every EXAMPLES section of the man pages, run as written (C examples built
# against this build's library, with its sanitizer flags).
$(BUILD)/tests/check-man-examples.log: $(TOOL_BIN) $(LIBA) FORCE
	$(Q)CC="$(CC) $(SANFLAGS)" $(call RUN_CHECK,man-examples) sh tests/man-examples.sh $(BINDIR_B) $(LIBA)
$(BUILD)/tests/check-determinism.log: $(TOOL_BIN) FORCE
	$(Q)$(if $(filter 1,$(SANITIZE) $(SEPARATE)),$(call RUN_CHECK,determinism) echo "determinism: skipped in this build",$(call RUN_CHECK,determinism) $(MAKE) --no-print-directory -s test-determinism)
# (Skipped in the sanitized build: its shared library is not what is installed.)
CHECK_LIBS := $(if $(filter 1,$(SANITIZE)),,$(LIBA) $(LIBSO) $(LIBSO_LINKS) $(TOOL_BIN))
$(BUILD)/tests/check-install-check.log: $(CHECK_LIBS) FORCE
	$(Q)$(if $(filter 1,$(SANITIZE)),$(call RUN_CHECK,install-check) echo "install-check: skipped in the sanitized build",MAKE=$(MAKE) $(call RUN_CHECK,install-check) sh tests/install-check.sh)
$(BUILD)/tests/check-layout.log: $(LIBA) $(ALL_PARTS_A) FORCE
	$(Q)$(call RUN_CHECK,layout) sh tests/layout-check.sh $(BUILD)
$(BUILD)/tests/check-size.log: $(LIBA) FORCE
	$(Q)$(call RUN_CHECK,size) $(MAKE) --no-print-directory -s size-check
$(BUILD)/tests/check-exported-symbols.log: $(CHECK_LIBS) FORCE
	$(Q)$(if $(filter 1,$(SANITIZE)),$(call RUN_CHECK,exported-symbols) echo "exported-symbols: skipped in the sanitized build",$(call RUN_CHECK,exported-symbols) sh tests/exported-symbols.sh $(LIBDIR_B) include)

# The same bytes across runs, thread counts and -O0/-O2: the tools built again
# at -O0 in build/o0 (CFLAGS=-O0 only), the outputs compared.
test-determinism: $(TOOL_BIN)
	$(Q)$(MAKE) --no-print-directory BUILD=build/o0 CFLAGS=-O0 tools
	$(Q)sh tests/determinism.sh $(abspath $(BINDIR_B)) $(abspath build/o0/bin)

# The end-to-end tests with every tool under valgrind memcheck.
# The end-to-end tests (the *_cli and bad-input binaries) with every tool
# under memcheck; SAMPLING_SANITIZE tells them that address-space limits
# (ulimit -v) do not apply to an instrumented run.
test-valgrind: deps $(TEST_BIN) $(TOOL_BIN)
	$(Q)command -v valgrind >/dev/null || { echo "test-valgrind: valgrind not installed"; exit 1; }
	$(Q)SAMPLING_BIN=$$(sh tests/valgrind-wrap.sh $(abspath $(BINDIR_B)) $(abspath $(BUILD)/valgrind-bin)) \
	  SAMPLING_SANITIZE=valgrind \
	  sh tests/run-all.sh $(filter %_cli $(BUILD)/tests/test_badinput_%,$(TEST_BIN))

man-lint:
	$(Q)if command -v mandoc >/dev/null 2>&1; then \
	  for m in $(MAN_PAGES); do mandoc -Tlint -Wwarning $$m || exit 1; done; \
	  echo "man pages: mandoc -Tlint -Wwarning clean ($(words $(MAN_PAGES)) pages)"; \
	else echo "man-lint: mandoc not installed (make deps installs it)"; exit 1; fi

# Installs only what is missing, with apt-get; does nothing when everything is there.
DEB_PKGS := libopenexr-dev libpng-dev libcmocka-dev mandoc pkg-config valgrind
deps:
	$(Q)missing=""; for p in $(DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null || exit 1; \
	fi

demo: deps tools
	$(Q)sh tests/demo.sh $(abspath bin)

# Benchmarks also want gnuplot for their plots (skipped, and said so, without it).
bench-deps: deps
	$(Q)dpkg-query -W -f='$${Status}' gnuplot-nox 2>/dev/null | grep -q 'ok installed' || \
	  command -v gnuplot >/dev/null 2>&1 || { echo "make bench: installing gnuplot-nox"; \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq gnuplot-nox >/dev/null || true; }

bench: bench-deps tools bench-bin
	$(Q)FULL=$(FULL) ONLY="$(ONLY)" sh bench/run.sh $(abspath bin) $(abspath $(BUILD)/bench)

# pkg-config: --libs gives -lsampling (the shared library, which needs libm
# itself); --static adds Libs.private, -lm, for the archive.
sampling.pc: FORCE
	$(say) GEN $@
	$(Q)printf '%s\n' 'prefix=$(PREFIX)' 'libdir=$(LIBDIR)' 'includedir=$(INCLUDEDIR)' '' \
	  'Name: sampling' 'Description: sample generators, discrepancy, reconstruction filters and spectra' \
	  'Version: $(VERSION)' 'Libs: -L$${libdir} -lsampling' 'Libs.private: -lm' 'Cflags: -I$${includedir}' > $@

install: all sampling.pc
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(PKGCONFIGDIR) \
	  $(DESTDIR)$(INCLUDEDIR)/sampling $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man3
	install -m 755 $(TOOL_BIN) $(DESTDIR)$(BINDIR)
	install -m 644 $(LIBA) $(DESTDIR)$(LIBDIR)
	install -m 755 $(LIBSO) $(DESTDIR)$(LIBDIR)
	ln -sf $(SOFILE) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SOFILE) $(DESTDIR)$(LIBDIR)/libsampling.so
	install -m 644 include/sampling.h $(DESTDIR)$(INCLUDEDIR)
	install -m 644 include/sampling/*.h $(DESTDIR)$(INCLUDEDIR)/sampling
	install -m 644 sampling.pc $(DESTDIR)$(PKGCONFIGDIR)
	install -m 644 $(wildcard man/*.1) $(DESTDIR)$(MANDIR)/man1
	install -m 644 $(wildcard man/*.3) $(DESTDIR)$(MANDIR)/man3

uninstall:
	rm -f $(TOOLS:%=$(DESTDIR)$(BINDIR)/%) $(DESTDIR)$(LIBDIR)/libsampling.a \
	  $(DESTDIR)$(LIBDIR)/$(SOFILE) $(DESTDIR)$(LIBDIR)/$(SONAME) $(DESTDIR)$(LIBDIR)/libsampling.so \
	  $(DESTDIR)$(INCLUDEDIR)/sampling.h $(DESTDIR)$(PKGCONFIGDIR)/sampling.pc \
	  $(patsubst man/%,$(DESTDIR)$(MANDIR)/man1/%,$(wildcard man/*.1)) \
	  $(patsubst man/%,$(DESTDIR)$(MANDIR)/man3/%,$(wildcard man/*.3))
	rm -rf $(DESTDIR)$(INCLUDEDIR)/sampling

clean:
	rm -rf build bin lib/libsampling.a lib/libsampling.so lib/libsampling.so.* sampling.pc demo-out

-include $(LIB_OBJ:.o=.d) $(COMMON_OBJ:.o=.d) $(TEST_BIN:=.d) $(TOOLS:%=$(BUILD)/tools/%.d) $(TEST_SUPPORT_OBJ:.o=.d)

# Keep intermediate objects (pattern-rule chains would delete them).
.SECONDARY:

# Benchmarks: bench/bench_*.c link the library and the tools' common code.
BENCH_SRC := $(sort $(wildcard bench/bench_*.c))
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)
$(BUILD)/bench/%.o: bench/%.c
	$(say) CC $<
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CPPFLAGS) -Ilib $(ALL_CFLAGS) -O3 $(DEPFLAGS) -c $< -o $@
$(BUILD)/bench/bench_%: $(BUILD)/bench/bench_%.o $(ALL_PARTS_A) $(LIBA)
	$(say) LD $@
	$(Q)$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ $(TOOL_LIBS) -o $@
bench-bin: $(BENCH_BIN)

# What the library adds to a small static program (libsampling(3), SIZE):
# a Halton-only program must stay under 100 KB; the switched builds it also
# checks go to build/size/.  Not in a sanitized build (its sizes mean nothing).
.PHONY: size-check
size-check: $(LIBA)
	$(Q)$(if $(filter 1,$(SANITIZE)),echo "size-check: skipped in the sanitized build",\
	  CC="$(CC)" MAKE="$(MAKE)" sh tests/size-check.sh $(LIBA))

FORCE:

comma := ,
# Fuzzing (libFuzzer, clang): make fuzz [FUZZ_SECONDS=30] runs every harness
# tests/fuzz/fuzz_*.c for that long, from its seed corpus tests/fuzz/corpus/NAME.
# (The AVX2 kernels are built without UBSan: clang 14 takes many minutes over
# their unrolled intrinsics with it, and no harness reaches them.)
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 30
FUZZ_BUILD   := build/fuzz
FUZZ_CFLAGS  := -std=c11 -ffp-contract=off -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
FUZZ_SRC     := $(sort $(wildcard tests/fuzz/fuzz_*.c))
FUZZ_BIN     := $(FUZZ_SRC:tests/fuzz/%.c=$(FUZZ_BUILD)/%)
FUZZ_OBJ     := $(LIB_SRC:%.c=$(FUZZ_BUILD)/%.o) $(COMMON_SRC:%.c=$(FUZZ_BUILD)/%.o)
$(FUZZ_BUILD)/%.o: %.c
	$(say) FUZZCC $<
	$(Q)mkdir -p $(dir $@)
	$(Q)$(FUZZ_CC) $(TOOL_CPPFLAGS) -Ilib $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link $(if $(findstring _avx2,$*),-fno-sanitize=undefined) $(DEPFLAGS) -c $< -o $@
$(FUZZ_BUILD)/fuzz_%: $(FUZZ_BUILD)/tests/fuzz/fuzz_%.o $(FUZZ_OBJ)
	$(say) LD $@
	$(Q)$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer $^ $(TOOL_LIBS) $(if $(findstring opts_,$*),-Wl$(comma)--wrap=exit) -o $@
fuzz-bin: $(FUZZ_BIN)
fuzz: fuzz-bin
	$(Q)command -v $(FUZZ_CC) >/dev/null || { echo "make fuzz: $(FUZZ_CC) not installed (apt-get install clang)"; exit 1; }
	$(Q)for f in $(FUZZ_BIN); do n=$$(basename $$f | sed 's/^fuzz_//'); \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$n; \
	  reg=$$(test -d tests/fuzz/regress/$$n && echo $(abspath tests/fuzz/regress)/$$n); \
	  echo "== $$f for $(FUZZ_SECONDS) s"; \
	  $$f -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -timeout=10 \
	    -detect_leaks=$$(case $$n in opts_*) echo 0;; *) echo 1;; esac) \
	    -artifact_prefix=$(abspath $(FUZZ_BUILD))/crash-$$n- $(abspath $(FUZZ_BUILD))/corpus/$$n \
	    $(abspath tests/fuzz/corpus)/$$n $$reg >$(FUZZ_BUILD)/$$n.log 2>&1; rc=$$?; \
	  grep -E '^(#|stat::|==|SUMMARY|Done)' $(FUZZ_BUILD)/$$n.log | tail -n 12; \
	  if [ $$rc -ne 0 ]; then \
	    echo "make fuzz: $$n failed (exit $$rc): $(FUZZ_BUILD)/$$n.log, $(FUZZ_BUILD)/crash-$$n-*"; exit 1; fi; \
	done
-include $(FUZZ_OBJ:.o=.d) $(FUZZ_SRC:tests/fuzz/%.c=$(FUZZ_BUILD)/tests/fuzz/%.d)

# The layout check: no cycle among the library's and the tools' part objects,
# and every module needing only the modules below it (tests/layout-check.sh).
.PHONY: check-layout
check-layout: lib tools
	$(Q)sh tests/layout-check.sh $(BUILD)

# The clang build: the library and the tools with clang, every warning an
# error, in build/clang (gcc and clang warn about different things; both
# must be clean).  Skipped, saying so, when clang is not installed.
.PHONY: check-clang
check-clang:
	$(Q)if command -v clang >/dev/null 2>&1; then \
	  $(MAKE) --no-print-directory BUILD=build/clang CC=clang CFLAGS="-O2 -g -Werror" lib tools; \
	else echo "check-clang: clang not installed, skipped"; fi

# ---- make test-cross: the same bits on aarch64 and armhf -------------------
# The library, tests/cross/matrix.c and the unit tests built with Debian's
# cross compilers (in build/cross-aarch64, build/cross-armhf) and run under
# qemu-user (-L the cross libc; no binfmt needed).  The matrix, a fixed set of
# the library's outputs in hex (every sampler and randomization, the sequences'
# parts, every discrepancy measure, every filter's values and response, the
# spectra, a small reconstruction), must equal the native one byte for byte;
# tests/cross/summary.sh prints the first differing line of each and fails.
# CROSS_REPORT=1 lists every differing line, grouped (for a report only: the
# target fails all the same).  cross-deps installs what is missing: the cross
# compilers, qemu-user and cmocka for arm64/armhf (Debian multiarch).
CROSS_ARCHS  ?= aarch64 armhf
CROSS_CFLAGS ?= -O2
cross_triple_aarch64 := aarch64-linux-gnu
cross_triple_armhf   := arm-linux-gnueabihf
cross_deb_aarch64    := arm64
cross_deb_armhf      := armhf
cross_qemu_aarch64   := qemu-aarch64
cross_qemu_armhf     := qemu-arm
CROSS_DEB_PKGS := qemu-user $(foreach a,$(CROSS_ARCHS),gcc-$(cross_triple_$(a)) \
  libc6-dev-$(cross_deb_$(a))-cross libcmocka-dev:$(cross_deb_$(a)))
# The unit tests run under qemu: all but those that run the tools (the *_cli
# and badinput ones) or test the tools' parts (which need OpenEXR and libpng,
# not installed for the cross targets); test_discrepancy_star links the one
# part it uses, tools/common/star_cost.c (plain C).
# Tests that are the library's with a few tool checks among them (bcc,
# capstar, kronecker, pixel, warp) run whole: their run_tool() calls find the
# native tools (SAMPLING_BIN, built first), so those checks are x86-64's.
CROSS_SKIP := badinput_images badinput_links badinput_outputs badinput_points badinput_sizes \
  discrep_cli progress_cli recon_cli sampgen_cli sampgen_start_cli spectrum_cli strat_cli \
  tools_cli badinput_specs optimize_cli format_double fuzz_regress imageio pointio recon
# Per architecture: the tests that do not compile there, printed with the
# reason by tests/cross/summary.sh.  Their references are __float128 (GCC has
# it on x86 only: aarch64's long double is binary128 itself, armhf's is
# double) and, on armhf, unsigned __int128 (no 128-bit integers on 32 bits).
CROSS_FLOAT128_TESTS := discrepancy_l2 stress_discrepancy stress_discrepancy_million
# On armhf, test_seq_radical's long double reference is only a double (it
# fails by an ulp there: 2 of its 16 tests).
CROSS_SKIP_aarch64 := $(CROSS_FLOAT128_TESTS)
CROSS_SKIP_armhf   := $(CROSS_FLOAT128_TESTS) stress_sequences seq_radical
CROSS_WHY_aarch64  := __float128 references, not in aarch64 GCC
CROSS_WHY_armhf    := __float128 references and __int128 in stress_sequences, not in 32-bit ARM GCC; seq_radical: long double reference is double
# Too slow under qemu for CI's time budget (qemu-user runs them about 30
# times slower than natively; test_strat_bestcandidate alone would take 15
# minutes): run only with CROSS_ALL=1.  The filter tests (test_filter,
# test_stress_filters) always run.
CROSS_SLOW := discrepancy_star exact_predicates spectrum strat_bestcandidate strat_disk stress_sequences
CROSS_TESTS = $(filter-out $(CROSS_SKIP:%=test_%) $(CROSS_SKIP_$(CROSS_ARCH):%=test_%) \
  $(if $(filter 1,$(CROSS_ALL)),,$(CROSS_SLOW:%=test_%)),$(TEST_SRC:tests/%.c=%))
# The slowest first, so that make -j ends sooner.
CROSS_TESTS_FIRST := test_filter test_stress_filters test_discrepancy_geometric
CROSS_DIR   := $(BUILD)/cross
CROSS_SUPPORT_OBJ := $(BUILD)/tests/support/check.o
# How a cross binary runs (empty natively: CROSS_ARCH unset).
CROSS_RUN    = $(if $(CROSS_ARCH),$(cross_qemu_$(CROSS_ARCH)) -L /usr/$(cross_triple_$(CROSS_ARCH)))
cross_make   = $(MAKE) --no-print-directory BUILD=build/cross-$(1) CROSS_ARCH=$(1) CROSS_ALL=$(CROSS_ALL) \
  CC=$(cross_triple_$(1))-gcc AR=$(cross_triple_$(1))-ar CFLAGS='$(CROSS_CFLAGS)'
.PHONY: test-cross cross-deps cross-all cross-bin cross-logs

test-cross: cross-deps
	$(Q)$(MAKE) --no-print-directory tools
	$(Q)$(MAKE) --no-print-directory cross-all

cross-all: $(CROSS_DIR)/matrix.txt $(CROSS_ARCHS:%=cross-run-%)
	$(Q)CROSS_REPORT=$(CROSS_REPORT) sh tests/cross/summary.sh $(CROSS_DIR)/matrix.txt \
	  $(foreach a,$(CROSS_ARCHS),$(a):build/cross-$(a))

cross-run-%: FORCE
	+$(Q)$(call cross_make,$*) cross-bin
	+$(Q)$(call cross_make,$*) cross-logs

# In a cross build (BUILD=build/cross-ARCH CROSS_ARCH=ARCH): the binaries,
# then the matrix and one log per unit test (tests/run-one.sh's format).
cross-bin: $(CROSS_DIR)/matrix $(CROSS_TESTS:%=$(CROSS_DIR)/%)
cross-logs: $(CROSS_DIR)/matrix.txt $(addprefix $(CROSS_DIR)/,$(addsuffix .log,\
  $(filter $(CROSS_TESTS),$(CROSS_TESTS_FIRST)) $(filter-out $(CROSS_TESTS_FIRST),$(CROSS_TESTS))))
	$(Q)printf '%s\n' $(CROSS_TESTS:%=$(CROSS_DIR)/%.log) > $(CROSS_DIR)/logs
	$(Q)printf '%s\n' "$(strip $(CROSS_SKIP_$(CROSS_ARCH):%=test_%))" "$(CROSS_WHY_$(CROSS_ARCH))" \
	  "$(if $(filter 1,$(CROSS_ALL)),,$(CROSS_SLOW:%=test_%))" > $(CROSS_DIR)/skipped

$(CROSS_DIR)/matrix.o: tests/cross/matrix.c
	$(say) CC $<
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(DEPFLAGS) -c $< -o $@
$(CROSS_DIR)/matrix: $(CROSS_DIR)/matrix.o $(LIBA)
	$(say) LD $@
	$(Q)$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ -lm -o $@
$(CROSS_DIR)/matrix.txt: $(CROSS_DIR)/matrix FORCE
	$(Q)$(CROSS_RUN) $< > $@.tmp && mv $@.tmp $@
$(CROSS_DIR)/test_%: $(BUILD)/tests/test_%.o $(CROSS_SUPPORT_OBJ) $(LIBA)
	$(say) LD $@
	$(Q)mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) $(LDFLAGS) $(TEST_LDFLAGS_$*) $^ $(CMOCKA_LIBS) -lm -lpthread -o $@
$(CROSS_DIR)/test_discrepancy_star: $(BUILD)/tools/common/star_cost.o
$(CROSS_DIR)/test_stress_discrepancy $(CROSS_DIR)/test_stress_discrepancy_million: \
  $(BUILD)/tests/support/l2_reference.o
$(CROSS_DIR)/test_%.log: $(CROSS_DIR)/test_% FORCE
	$(Q)SAMPLING_BIN=$(abspath bin) sh tests/cross/run-one.sh $@ $< $(CROSS_RUN)
-include $(CROSS_DIR)/matrix.d

cross-deps:
	$(Q)if [ "$$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi; update=; \
	for a in $(foreach a,$(CROSS_ARCHS),$(cross_deb_$(a))); do \
	  dpkg --print-foreign-architectures | grep -qx $$a || { $$SUDO dpkg --add-architecture $$a && update=1; } || exit 1; done; \
	missing=""; for p in $(CROSS_DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; done; \
	if [ -n "$$missing$$update" ]; then \
	  echo "make cross-deps: installing$$missing"; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq \
	    --no-install-recommends $$missing >/dev/null || exit 1; \
	fi
