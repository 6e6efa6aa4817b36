# strahl - one non-recursive GNU Makefile.
#
#   make render      render examples/*.scene into build/examples/*.png
#   make check       every test (unit, diagnostics, hostile input, conformance)
#   make numerics    the full scale and offset sweeps of tests/numerics
#   make bench       benchmarks (figures, not pass/fail)
#   make tables      copy the coverage tables of the last runs from build/ to tests/
#   make animations  POV-Ray's animation samples by both renderers (figures)
#   make install     PREFIX=/usr/local DESTDIR=
# build/strahl-mpi (src/mpi) is built too where Open MPI is installed.
#
# Knobs: V=1 (show commands), WERROR=1 (warnings are errors, CI),
# SANITIZE=address,undefined, CFLAGS (yours; the project's own flags are added).

.DEFAULT_GOAL := all
.DELETE_ON_ERROR:
.SUFFIXES:

PREFIX     ?= /usr/local
DESTDIR    ?=
BINDIR      = $(PREFIX)/bin
MANDIR      = $(PREFIX)/share/man
SHAREDIR    = $(PREFIX)/share/strahl

CC         ?= cc
CFLAGS     ?= -O2 -g
LDFLAGS    ?=
BISON      ?= bison
FLEX       ?= flex
PKG_CONFIG ?= pkg-config
B          := build

ifeq ($(V),1)
Q :=
say :=
else
Q := @
say = @printf '  %-7s %s\n' $(1) $(2);
endif

# ---- bootstrap: installs missing Debian packages (as root) -----------------
# build/config.mk is an included makefile: GNU make remakes it first, which
# runs the bootstrap, and then re-reads it with pkg-config's answers.
NO_CONFIG_GOALS := clean uninstall help
ifeq ($(filter-out $(NO_CONFIG_GOALS),$(or $(MAKECMDGOALS),all)),)
else
-include $(B)/config.mk
endif
$(B)/config.mk: tools/bootstrap.sh
	$(Q)mkdir -p $(B)
	$(Q)sh tools/bootstrap.sh
	$(Q){ echo "PKG_CFLAGS := $$($(PKG_CONFIG) --cflags libpng libjpeg OpenEXR cmocka freetype2)"; \
	      echo "PKG_LIBS := $$($(PKG_CONFIG) --libs libpng libjpeg freetype2) -lgif -lOpenEXRCore-3_1 $$($(PKG_CONFIG) --libs-only-L OpenEXR)"; \
	      echo "CMOCKA_LIBS := $$($(PKG_CONFIG) --libs cmocka)"; \
	      if command -v mpicc >/dev/null 2>&1 && mpicc --showme:compile >/dev/null 2>&1; then \
		echo "MPI_CFLAGS := $$(mpicc --showme:compile)"; echo "MPI_LIBS := $$(mpicc --showme:link)"; \
	      elif $(PKG_CONFIG) --exists ompi-c 2>/dev/null; then \
		echo "MPI_CFLAGS := $$($(PKG_CONFIG) --cflags ompi-c)"; echo "MPI_LIBS := $$($(PKG_CONFIG) --libs ompi-c)"; \
	      fi; } > $@.tmp && mv $@.tmp $@

# ---- flags ------------------------------------------------------------------
WARN := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
	-Wwrite-strings -Wundef -Wformat=2 -Wpointer-arith -Wold-style-definition \
	-Wmissing-declarations -Wvla
ifeq ($(WERROR),1)
WARN += -Werror
endif
SAN :=
ifneq ($(SANITIZE),)
SAN := -fsanitize=$(SANITIZE) -fno-omit-frame-pointer -fno-sanitize-recover=all
endif
ALL_CFLAGS  = -std=c99 -D_XOPEN_SOURCE=700 -fopenmp -Iinclude -Isrc -I$(B)/gen \
	      $(PKG_CFLAGS) $(WARN) $(SAN) -MMD -MP $(CFLAGS)
ALL_LDFLAGS = -fopenmp $(SAN) $(LDFLAGS)
LIBS        = $(PKG_LIBS) -lm
# Generated scanner/parser: the project's warnings minus what the generators
# cannot avoid.
GEN_CFLAGS  = $(ALL_CFLAGS) -Wno-unused-function -Wno-sign-compare -Wno-missing-prototypes \
	      -Wno-missing-declarations -Wno-unused-parameter

# ---- sources ----------------------------------------------------------------
# src/mpi is strahl-mpi's own (MPI's headers), not the library's
LIB_SRC   := $(sort $(filter-out src/mpi/%,$(wildcard src/*/*.c)))
MPI_SRC   := $(sort $(wildcard src/mpi/*.c))
GRAMMAR_Y := $(wildcard grammar/*.y)
GRAMMAR_L := $(wildcard grammar/*.l)
GEN_C     := $(patsubst grammar/%.y,$(B)/gen/%.tab.c,$(GRAMMAR_Y)) \
	     $(patsubst grammar/%.l,$(B)/gen/%.lex.c,$(GRAMMAR_L))
GEN_H     := $(patsubst grammar/%.y,$(B)/gen/%.tab.h,$(GRAMMAR_Y)) \
	     $(patsubst grammar/%.l,$(B)/gen/%.lex.h,$(GRAMMAR_L))
LIB_OBJ   := $(patsubst src/%.c,$(B)/obj/%.o,$(LIB_SRC)) \
	     $(patsubst $(B)/gen/%.c,$(B)/obj/gen/%.o,$(GEN_C))
MAIN_OBJ  := $(B)/obj/main.o
LIB       := $(B)/libstrahl.a
BIN       := $(B)/strahl
# strahl-mpi: built when Open MPI's compiler wrapper (or pkg-config's ompi-c)
# is there (Debian: libopenmpi-dev, which the bootstrap installs)
MPI_OBJ   := $(patsubst src/%.c,$(B)/obj/%.o,$(MPI_SRC))
ifneq ($(MPI_LIBS),)
MPI_BIN   := $(B)/strahl-mpi
endif
TEST_SRC  := $(sort $(wildcard tests/unit/test_*.c))
TEST_BIN  := $(patsubst tests/unit/%.c,$(B)/tests/%,$(TEST_SRC))

all: $(BIN) $(MPI_BIN)

.SECONDARY: $(GEN_C) $(GEN_H)

$(B)/gen/%.tab.c $(B)/gen/%.tab.h: grammar/%.y
	$(call say,BISON,$<)
	@mkdir -p $(@D)
	$(Q)$(BISON) -Wall -Werror --defines=$(B)/gen/$*.tab.h -o $(B)/gen/$*.tab.c $<

$(B)/gen/%.lex.c $(B)/gen/%.lex.h: grammar/%.l
	$(call say,FLEX,$<)
	@mkdir -p $(@D)
	$(Q)$(FLEX) --header-file=$(B)/gen/$*.lex.h -o $(B)/gen/$*.lex.c $<

$(B)/obj/gen/%.o: $(B)/gen/%.c | $(GEN_H)
	$(call say,CC,$<)
	@mkdir -p $(@D)
	$(Q)$(CC) $(GEN_CFLAGS) -c -o $@ $<

$(B)/obj/%.o: src/%.c $(B)/config.mk | $(GEN_H)
	$(call say,CC,$<)
	@mkdir -p $(@D)
	$(Q)$(CC) $(ALL_CFLAGS) -c -o $@ $<

$(B)/obj/mpi/%.o: src/mpi/%.c $(B)/config.mk | $(GEN_H)
	$(call say,MPICC,$<)
	@mkdir -p $(@D)
	$(Q)$(CC) $(ALL_CFLAGS) $(MPI_CFLAGS) -c -o $@ $<

$(B)/strahl-mpi: $(MPI_OBJ) $(LIB)
	$(call say,LINK,$@)
	$(Q)$(CC) $(ALL_LDFLAGS) -o $@ $(MPI_OBJ) $(LIB) $(LIBS) $(MPI_LIBS) -lpthread

$(LIB): $(LIB_OBJ)
	$(call say,AR,$@)
	$(Q)rm -f $@ && ar rcs $@ $^

$(BIN): $(MAIN_OBJ) $(LIB)
	$(call say,LINK,$@)
	$(Q)$(CC) $(ALL_LDFLAGS) -o $@ $(MAIN_OBJ) $(LIB) $(LIBS)

$(B)/tests/%: tests/unit/%.c $(LIB) $(B)/config.mk
	$(call say,CC,$<)
	@mkdir -p $(@D)
	$(Q)$(CC) $(ALL_CFLAGS) -Wno-missing-prototypes -Wno-missing-declarations \
		-MF $(B)/tests/$*.d -o $@ $< $(ALL_LDFLAGS) $(LIB) $(LIBS) $(CMOCKA_LIBS)

-include $(wildcard $(B)/obj/*.d $(B)/obj/*/*.d $(B)/obj/gen/*.d $(B)/tests/*.d)

# ---- the main job: render the examples through the installed make fragment --
EXAMPLES := $(sort $(wildcard examples/*.scene))
EXAMPLE_PNG := $(patsubst examples/%.scene,$(B)/examples/%.png,$(EXAMPLES))
STRAHL := $(BIN)
STRAHL_DEP := $(BIN)
STRAHL_FLAGS := --quiet
include share/strahl.mk
$(eval $(call strahl_rule,$(B)/examples,examples))

render: $(BIN) $(EXAMPLE_PNG)
ifeq ($(EXAMPLES),)
	$(STRAHL) render -o $(B)/examples/demo.png
endif

# ---- tests -------------------------------------------------------------------
check: $(BIN) $(MPI_BIN) $(TEST_BIN) $(B)/tests/fuzz_replay $(B)/bench/strahl_mesh
	$(Q)sh tests/check.sh $(B)

# the fuzz entry point as a replay program for tests/fuzz/regressions
$(B)/tests/fuzz_replay: tests/fuzz/fuzz_replay.c tests/fuzz/fuzz_common.c $(LIB) $(B)/config.mk
	$(call say,CC,$<)
	@mkdir -p $(@D)
	$(Q)$(CC) $(ALL_CFLAGS) -o $@ tests/fuzz/fuzz_replay.c tests/fuzz/fuzz_common.c \
		$(ALL_LDFLAGS) $(LIB) $(LIBS)

conformance: $(BIN)
	$(Q)sh tests/conformance.sh $(B)

numerics: $(BIN)
	$(Q)STRAHL=$(abspath $(STRAHL)) ROOT=$(CURDIR) B=$(B) NUMERICS_FULL=1 sh tests/numerics/sweep.sh

references: $(BIN)
	$(Q)sh tests/references.sh $(B)

# (Embree, the mesh section's ceiling, for the bench only: strahl does not link it)
bench: $(BIN) $(MPI_BIN) $(B)/bench/strahl_mesh
	$(Q)sh tools/bootstrap.sh libembree-dev || echo "bench: without libembree-dev the mesh section has no Embree figure"
	$(Q)sh tools/bench.sh $(B)

# the speed/accuracy curve of both renderers
tradeoff: $(BIN)
	$(Q)sh tools/bootstrap.sh gnuplot-nox
	$(Q)sh tools/tradeoff.sh $(B)

# The committed tables, refreshed from the last runs in the build folder
# (make check, make samples and make tradeoff write only under $(B)/).
tables:
	$(Q)test -s $(B)/conformance/README.md || { echo "tables: run make check (or make conformance) first"; exit 1; }
	cp $(B)/conformance/README.md tests/scenes/README.md
	$(Q)if [ -e $(B)/samples/README.full ]; then cp $(B)/samples/README.md tests/samples/README.md; \
	else echo "tables: no whole make samples run in $(B)/samples: tests/samples/README.md kept"; fi

# POV-Ray's own sample scenes rendered by both (POV-Ray's pictures cached)
samples: $(BIN)
	$(Q)sh tools/bootstrap.sh povray-examples
	$(Q)sh tools/samples.sh $(B)

# POV-Ray's animation samples, every frame by both (figures; not in make check)
animations: $(BIN)
	$(Q)sh tools/bootstrap.sh povray-examples
	$(Q)sh tools/animations.sh $(B)

# make bench's intersection-only mesh rate (tools/bench/strahl_mesh.c)
$(B)/bench/strahl_mesh: tools/bench/strahl_mesh.c $(LIB) $(B)/config.mk
	$(call say,CC,$@)
	@mkdir -p $(@D)
	$(Q)$(CC) $(ALL_CFLAGS) -o $@ tools/bench/strahl_mesh.c $(LIB) $(ALL_LDFLAGS) $(LIBS)

# ---- fuzzing: libFuzzer (make fuzz, make fuzz-long) and AFL++ (make fuzz-afl) --
# Two harnesses (tests/fuzz/README.md), built with clang and
# -fsanitize=fuzzer,address,undefined over one set of instrumented objects:
#   build/fuzz/fuzz_lower   compile + lower, no render (the fast one)
#   build/fuzz/fuzz_render  compile + lower + an 8x6 render on one thread
# Both read the corpus of build/fuzz/corpus/HARNESS (kept between runs), the
# seeds of build/fuzz/seeds (every test scene, the examples, the regressions
# and POV-Ray's samples, their include folders on STRAHL_PATH) and the
# dictionary tests/fuzz/sdl.dict; they run in build/fuzz/run (what #fopen
# writes lands there); crashes go to build/fuzz/artifacts/.
#   make fuzz [FUZZ_SECONDS=60]   both, FUZZ_SECONDS split evenly between them
#   make fuzz-long [FUZZ_LONG_SECONDS=3600] [FUZZ_JOBS=8] [FUZZ_WORKERS=1]
#       the parse-and-lower harness for hours at nice 19 (overnight: 8 jobs of
#       an hour on one core): libFuzzer -jobs=FUZZ_JOBS -workers=FUZZ_WORKERS,
#       each job FUZZ_LONG_SECONDS (a finding ends its job, the next goes on;
#       one worker a core at most), the corpus kept in build/fuzz/corpus/lower,
#       the jobs' logs in build/fuzz/run/fuzz-N.log; at the end it prints the
#       executions of the run and the running total (tests/fuzz/TOTAL.md plus
#       this run: add the run's line to TOTAL.md by hand).
#   make fuzz-afl                 the parse-and-lower harness under AFL++
# FUZZ_SAN: the sanitizers (e.g. FUZZ_SAN="-fsanitize=address,undefined,float-cast-overflow,
# float-divide-by-zero", with B=build/ff for a build of its own).
FUZZ_SECONDS ?= 60
FUZZ_LONG_SECONDS ?= 3600
FUZZ_JOBS ?= 8
FUZZ_WORKERS ?= 1
FUZZ_CFLAGS = -std=c99 -D_XOPEN_SOURCE=700 -fopenmp -Iinclude -Isrc -I$(B)/gen $(PKG_CFLAGS) \
	-O1 -g -fno-omit-frame-pointer -w -fno-sanitize-recover=all
FUZZ_SAN = -fsanitize=address,undefined
FUZZ_OBJ := $(patsubst src/%.c,$(B)/fuzz/obj/%.o,$(LIB_SRC)) \
	    $(patsubst $(B)/gen/%.c,$(B)/fuzz/obj/gen/%.o,$(GEN_C)) $(B)/fuzz/obj/fuzz_common.o
$(B)/fuzz/.deps: tools/bootstrap.sh
	@mkdir -p $(@D)
	$(Q)sh tools/bootstrap.sh clang libclang-rt-14-dev afl++
	@touch $@
$(B)/fuzz/obj/gen/%.o: $(B)/gen/%.c $(B)/fuzz/.deps | $(GEN_H)
	$(call say,CLANG,$<)
	@mkdir -p $(@D)
	$(Q)clang $(FUZZ_CFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer-no-link -MMD -MP -c -o $@ $<
$(B)/fuzz/obj/fuzz_common.o: tests/fuzz/fuzz_common.c $(B)/fuzz/.deps | $(GEN_H)
	$(call say,CLANG,$<)
	@mkdir -p $(@D)
	$(Q)clang $(FUZZ_CFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer-no-link -MMD -MP -c -o $@ $<
$(B)/fuzz/obj/%.o: src/%.c $(B)/fuzz/.deps | $(GEN_H)
	$(call say,CLANG,$<)
	@mkdir -p $(@D)
	$(Q)clang $(FUZZ_CFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer-no-link -MMD -MP -c -o $@ $<
.SECONDARY: $(FUZZ_OBJ)
-include $(wildcard $(B)/fuzz/obj/*.d $(B)/fuzz/obj/*/*.d)
# main() is fuzz_main.c's (the driver on a 1 GiB stack): libFuzzer without its own
FUZZ_NO_MAIN = $(shell clang -print-resource-dir 2>/dev/null)/lib/linux/libclang_rt.fuzzer_no_main-x86_64.a
$(B)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_main.c $(FUZZ_OBJ)
	$(call say,CLANG,$@)
	$(Q)clang $(FUZZ_CFLAGS) $(FUZZ_SAN) -fsanitize=fuzzer-no-link -o $@ $< tests/fuzz/fuzz_main.c $(FUZZ_OBJ) \
		$(FUZZ_NO_MAIN) -lstdc++ -lpthread $(LIBS)
$(B)/fuzz/fuzz_lower_afl: tests/fuzz/fuzz_lower.c tests/fuzz/fuzz_main.c tests/fuzz/fuzz_common.c $(LIB_SRC) $(GEN_C) $(B)/fuzz/.deps
	$(call say,AFL-CC,$@)
	$(Q)AFL_USE_ASAN=1 afl-clang-fast $(FUZZ_CFLAGS) -DSTRAHL_FUZZ_AFL -o $@ tests/fuzz/fuzz_lower.c \
		tests/fuzz/fuzz_main.c tests/fuzz/fuzz_common.c $(LIB_SRC) $(GEN_C) $(LIBS)
FUZZ_RUN = FUZZ_B=$(B) sh tests/fuzz/run.sh
fuzz: $(B)/fuzz/fuzz_lower $(B)/fuzz/fuzz_render
	$(Q)$(FUZZ_RUN) lower $$(( $(FUZZ_SECONDS) - $(FUZZ_SECONDS) / 2 ))
	$(Q)$(FUZZ_RUN) render $$(( $(FUZZ_SECONDS) / 2 ))
fuzz-long: $(B)/fuzz/fuzz_lower
	$(Q)FUZZ_B=$(B) nice -n 19 sh tests/fuzz/run.sh lower $(FUZZ_LONG_SECONDS) -jobs=$(FUZZ_JOBS) -workers=$(FUZZ_WORKERS)
fuzz-afl: $(B)/fuzz/fuzz_lower_afl
	$(Q)FUZZ_B=$(B) sh tests/fuzz/run.sh --seeds-only
	AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1 \
		afl-fuzz -i $(B)/fuzz/seeds -o $(B)/fuzz/afl-out -x tests/fuzz/sdl.dict -V $(FUZZ_SECONDS) -t 10000 \
		-- $(B)/fuzz/fuzz_lower_afl

# ---- install -----------------------------------------------------------------
install: $(BIN) $(MPI_BIN)
	install -d '$(DESTDIR)$(BINDIR)' '$(DESTDIR)$(MANDIR)/man1' '$(DESTDIR)$(MANDIR)/man5' '$(DESTDIR)$(SHAREDIR)'
	install -m 755 $(BIN) '$(DESTDIR)$(BINDIR)/strahl'
	install -m 644 man/strahl.1 '$(DESTDIR)$(MANDIR)/man1/strahl.1'
	install -m 644 man/strahl-scene.5 '$(DESTDIR)$(MANDIR)/man5/strahl-scene.5'
	install -m 644 share/strahl.mk '$(DESTDIR)$(SHAREDIR)/strahl.mk'
ifneq ($(MPI_BIN),)
	install -m 755 $(MPI_BIN) '$(DESTDIR)$(BINDIR)/strahl-mpi'
	install -m 644 man/strahl-mpi.1 '$(DESTDIR)$(MANDIR)/man1/strahl-mpi.1'
endif

uninstall:
	rm -f '$(DESTDIR)$(BINDIR)/strahl' '$(DESTDIR)$(MANDIR)/man1/strahl.1' \
	      '$(DESTDIR)$(BINDIR)/strahl-mpi' '$(DESTDIR)$(MANDIR)/man1/strahl-mpi.1' \
	      '$(DESTDIR)$(MANDIR)/man5/strahl-scene.5' '$(DESTDIR)$(SHAREDIR)/strahl.mk'
	-rmdir '$(DESTDIR)$(SHAREDIR)' 2>/dev/null

clean:
	rm -rf $(B)

help:
	@sed -n '2,13p' Makefile

.PHONY: all render check conformance numerics references tables bench tradeoff samples animations fuzz fuzz-long fuzz-afl install uninstall clean help
