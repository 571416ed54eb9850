# Makefile.am for nullray: one non-recursive Makefile for the whole tree.
#
#   make              builds src/libnullray.a and ./nullray
#   make check        builds and runs the cmocka tests (TAP), the sanitized copies of the
#                     error and fuzz tests, and the shell tests
#   make distcheck    builds and tests the tarball in a VPATH build with a read-only srcdir

ACLOCAL_AMFLAGS = -I m4 --install

# -ffp-contract=off: gcc contracts a*b+c into FMA under -std=gnu*, clang always; either changes
# results in the last bits between builds and hosts (build-facts §6).
AM_CPPFLAGS = -I$(top_srcdir)/src $(OPENEXR_CFLAGS) $(PNG_CFLAGS) $(FREETYPE_CFLAGS) $(CMOCKA_CFLAGS)
AM_CFLAGS = -std=c17 -O2 -Wall -Wextra -ffp-contract=off $(PTHREAD_CFLAGS)
AM_CXXFLAGS = -O2 -Wall -Wextra -ffp-contract=off $(PTHREAD_CFLAGS)
AM_LDFLAGS = $(PTHREAD_CFLAGS)
# Silences "ar: `u' modifier ignored since `D' is default".
ARFLAGS = cr

# ---------------------------------------------------------------- the library
NR_CORE_SOURCES = \
	src/arena.c \
	src/diag.c \
	src/lex.c \
	src/parse.c \
	src/parse_directive.c \
	src/parse_builtin.c \
	src/parse_datafile.c \
	src/parse_feature.c \
	src/parse_internal.c \
	src/parse_query.c \
	src/parse_spline.c \
	src/parse_expr.c \
	src/parse_object.c \
	src/parse_shape.c \
	src/parse_implicit.c \
	src/parse_expand.c \
	src/parse_texture.c \
	src/parse_media.c \
	src/parse_camera.c \
	src/parse_mesh.c \
	src/expr.c \
	src/scene.c \
	src/dump.c \
	src/image.c \
	src/geometry.c \
	src/shape.c \
	src/shape_basic.c \
	src/shape_poly.c \
	src/shape_polygon.c \
	src/shape_isosurface.c \
	src/shape_sweep.c \
	src/shape_revolve.c \
	src/shape_heightfield.c \
	src/shape_parametric.c \
	src/shape_mesh.c \
	src/mesh.c \
	src/sparsegrid.c \
	src/bake.c \
	src/interrupt.c \
	src/checkpoint.c \
	src/merge.c \
	src/picture.c \
	src/font.c \
	src/csg.c \
	src/bvh.c \
	src/medium.c \
	src/material.c \
	src/pattern.c \
	src/imagemap.c \
	src/light.c \
	src/world.c \
	src/render.c \
	src/guide.c \
	src/lightdepth.c \
	src/majorant.c \
	src/noise.c \
	src/export.c \
	src/report.c

NR_CORE_HDRS = \
	src/arena.h \
	src/diag.h \
	src/lex.h \
	src/parse.h \
	src/parse_int.h \
	src/expr.h \
	src/scene.h \
	src/vecmath.h \
	src/image.h \
	src/geometry.h \
	src/mesh.h \
	src/shim_mesh.h \
	src/shim_vdb.h \
	src/sparsegrid.h \
	src/bake.h \
	src/interrupt.h \
	src/checkpoint.h \
	src/exact.h \
	src/merge.h \
	src/shape.h \
	src/font.h \
	src/picture.h \
	src/csg.h \
	src/bvh.h \
	src/medium.h \
	src/material.h \
	src/pattern.h \
	src/imagemap.h \
	src/light.h \
	src/world.h \
	src/render.h \
	src/lightdepth.h \
	src/guide.h \
	src/sampler.h \
	src/majorant.h \
	src/noise.h \
	src/export.h \
	src/report.h

# The C++ shims (OpenMesh, OpenVDB) behind their C headers, in a library of their own: the
# sanitized tests compile the C core again and link these as they are.
NR_SHIM_SOURCES = \
	src/shim_mesh.cc \
	src/shim_vdb.cc

noinst_LIBRARIES = src/libnullray.a src/libnrshim.a
src_libnullray_a_SOURCES = $(NR_CORE_SOURCES) $(NR_CORE_HDRS)
src_libnrshim_a_SOURCES = $(NR_SHIM_SOURCES)
src_libnrshim_a_CPPFLAGS = $(AM_CPPFLAGS) $(OPENMESH_CFLAGS)
# OpenMesh's Property.hh trips g++'s -Wmaybe-uninitialized (build-facts)
src_libnrshim_a_CXXFLAGS = $(AM_CXXFLAGS) -Wno-maybe-uninitialized

# What every program links besides its own code: the shims are C++, so libstdc++ comes last.
# libm is in $(LIBS), which automake appends to every link.
NR_SHIM_LIBS = src/libnrshim.a $(OPENMESH_LIBS) $(OPENVDB_LIBS) -lstdc++
NR_LIBS = src/libnullray.a $(NR_SHIM_LIBS) $(OPENEXRCORE_LIBS) $(PNG_LIBS) $(FREETYPE_LIBS) \
	$(PTHREAD_LIBS)

# ---------------------------------------------------------------- the program
bin_PROGRAMS = nullray
nullray_SOURCES = src/main.c
nullray_LDADD = $(NR_LIBS)

dist_man_MANS = man/nullray.1

# ---------------------------------------------------------------- tests
# cmocka tests: one program per tests/NAME.c, linked with the library (default LDADD).
check_PROGRAMS = \
	tests/test_lex \
	tests/test_expr \
	tests/test_parse \
	tests/test_errors \
	tests/test_fuzz \
	tests/test_render \
	tests/test_image \
	tests/test_sampling \
	tests/test_guide \
	tests/test_geometry \
	tests/test_csg \
	tests/test_mesh \
	tests/hard/test_hard \
	tests/fuzz/replay
LDADD = $(NR_LIBS) $(CMOCKA_LIBS)

tests_test_lex_SOURCES = tests/test_lex.c
tests_test_expr_SOURCES = tests/test_expr.c tests/support.h
tests_test_parse_SOURCES = tests/test_parse.c tests/support.h tests/stats.h
tests_test_errors_SOURCES = tests/test_errors.c tests/support.h
tests_test_fuzz_SOURCES = tests/test_fuzz.c
tests_test_render_SOURCES = tests/test_render.c tests/frame.h tests/stats.h tests/support.h
tests_test_image_SOURCES = tests/test_image.c tests/stats.h tests/support.h
tests_test_sampling_SOURCES = tests/test_sampling.c tests/stats.h
tests_test_guide_SOURCES = tests/test_guide.c tests/stats.h
tests_test_geometry_SOURCES = tests/test_geometry.c tests/solid.h tests/stats.h tests/support.h
tests_test_csg_SOURCES = tests/test_csg.c tests/solid.h tests/frame.h tests/stats.h tests/support.h
tests_test_mesh_SOURCES = tests/test_mesh.c tests/solid.h tests/stats.h tests/support.h
tests_hard_test_hard_SOURCES = tests/hard/test_hard.c tests/frame.h tests/stats.h tests/support.h
# The fuzz harness on its regression corpus (tests/fuzz/README.md)
tests_fuzz_replay_SOURCES = tests/fuzz/replay.c tests/fuzz/fuzz_parse.c

# The same error and fuzz tests, compiled together with the core sources under ASan+UBSan.
# They are built and run whenever configure found that $(CC) can link sanitized programs.
NR_SAN_LDADD = $(NR_SHIM_LIBS) $(CMOCKA_LIBS) $(OPENEXRCORE_LIBS) $(PNG_LIBS) $(FREETYPE_LIBS) \
	$(PTHREAD_LIBS)

tests_test_errors_san_SOURCES = $(NR_CORE_SOURCES) tests/test_errors.c
tests_test_errors_san_CFLAGS = $(AM_CFLAGS) -g $(SAN_FLAGS)
tests_test_errors_san_LDFLAGS = $(AM_LDFLAGS) $(SAN_FLAGS)
tests_test_errors_san_LDADD = $(NR_SAN_LDADD)

tests_test_fuzz_san_SOURCES = $(NR_CORE_SOURCES) tests/test_fuzz.c
tests_test_fuzz_san_CFLAGS = $(AM_CFLAGS) -g $(SAN_FLAGS)
tests_test_fuzz_san_LDFLAGS = $(AM_LDFLAGS) $(SAN_FLAGS)
tests_test_fuzz_san_LDADD = $(NR_SAN_LDADD)

tests_test_image_san_SOURCES = src/image.c tests/test_image.c
tests_test_image_san_CFLAGS = $(AM_CFLAGS) -g $(SAN_FLAGS)
tests_test_image_san_LDFLAGS = $(AM_LDFLAGS) $(SAN_FLAGS)
tests_test_image_san_LDADD = $(NR_SAN_LDADD)

tests_fuzz_replay_san_SOURCES = $(NR_CORE_SOURCES) tests/fuzz/replay.c tests/fuzz/fuzz_parse.c
tests_fuzz_replay_san_CFLAGS = $(AM_CFLAGS) -g $(SAN_FLAGS)
tests_fuzz_replay_san_LDFLAGS = $(AM_LDFLAGS) $(SAN_FLAGS)
tests_fuzz_replay_san_LDADD = $(NR_SAN_LDADD)

if HAVE_SANITIZERS
check_PROGRAMS += tests/test_errors_san tests/test_fuzz_san tests/test_image_san \
	tests/fuzz/replay_san
endif

# Shell tests: exit status 0 = PASS, 77 = SKIP, 99 = ERROR, anything else = FAIL.
NR_SH_TESTS = \
	tests/cli.sh \
	tests/scenes.sh \
	tests/dump.sh \
	tests/grammar.sh \
	tests/includes.sh \
	tests/language.sh \
	tests/isosurface.sh \
	tests/roundtrip.sh \
	tests/surfaces.sh \
	tests/render.sh \
	tests/mesh.sh \
	tests/vdb.sh \
	tests/signals.sh \
	tests/checkpoint.sh \
	tests/scaleout.sh \
	tests/scaleout-recipes.sh \
	tests/pixel.sh \
	tests/limits.sh \
	tests/povray.sh \
	tests/no-povray.sh

TESTS = $(check_PROGRAMS) $(NR_SH_TESTS)

# What every test sees. Paths are absolute, so a test may cd (into a temporary folder, say)
# and still find its inputs ($top_srcdir/scenes/...) and the binary ($NULLRAY). Outputs go in
# the current (build) folder or under tests/out/, never in $top_srcdir: distcheck makes the
# source tree read-only. The sanitizers exit with $(NR_SAN_EXIT); LeakSanitizer skips the
# libraries' own leaks listed in tests/lsan.supp; user settings in ASAN_OPTIONS, UBSAN_OPTIONS
# and LSAN_OPTIONS come last and win.
NR_SAN_EXIT = 99
AM_TESTS_ENVIRONMENT = \
	top_srcdir='$(abs_top_srcdir)'; \
	top_builddir='$(abs_top_builddir)'; \
	NULLRAY='$(abs_top_builddir)/nullray$(EXEEXT)'; \
	CMOCKA_MESSAGE_OUTPUT=TAP; \
	NR_SAN_EXIT=$(NR_SAN_EXIT); \
	ASAN_OPTIONS="detect_leaks=1:exitcode=$(NR_SAN_EXIT)$${ASAN_OPTIONS:+:$$ASAN_OPTIONS}"; \
	UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=$(NR_SAN_EXIT)$${UBSAN_OPTIONS:+:$$UBSAN_OPTIONS}"; \
	LSAN_OPTIONS="suppressions=$(abs_top_srcdir)/tests/lsan.supp:print_suppressions=0$${LSAN_OPTIONS:+:$$LSAN_OPTIONS}"; \
	export top_srcdir top_builddir NULLRAY CMOCKA_MESSAGE_OUTPUT NR_SAN_EXIT ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS;

# C tests speak TAP (CMOCKA_MESSAGE_OUTPUT=TAP), so every test case is counted. cmocka exits
# with the number of failed cases, which --ignore-exit keeps from counting twice; a crash still
# shows as "too few tests run" through the TAP plan. tests/tap-run turns a sanitizer report at
# exit (status $(NR_SAN_EXIT)) into a TAP "Bail out!", an ERROR, and cmocka's skips ("not ok N
# # SKIP", a FAIL to the driver) into TAP's ("ok N # SKIP").
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
AM_LOG_DRIVER_FLAGS = --ignore-exit
LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/tap-run

TEST_EXTENSIONS = .sh
SH_LOG_COMPILER = $(TEST_SHELL)
SH_LOG_DRIVER = $(SHELL) $(top_srcdir)/build-aux/test-driver

clean-local:
	-rm -rf tests/out tests/fuzz/work

# ---------------------------------------------------------------- fuzzing (not a test)
# libFuzzer over the front end, built with clang, ASan and UBSan (tests/fuzz/run):
#   make fuzz FUZZ_TIME=3600 FUZZ_JOBS=2
FUZZ_TIME = 60
FUZZ_JOBS = 1
fuzz: src/libnrshim.a
	srcdir='$(srcdir)' FUZZ_TIME='$(FUZZ_TIME)' FUZZ_JOBS='$(FUZZ_JOBS)' \
	NR_FUZZ_SOURCES='$(NR_CORE_SOURCES)' \
	NR_FUZZ_CPPFLAGS='$(DEFS) -I$(top_builddir) $(AM_CPPFLAGS) $(CPPFLAGS)' \
	NR_FUZZ_LIBS='$(NR_SHIM_LIBS) $(OPENEXRCORE_LIBS) $(PNG_LIBS) $(FREETYPE_LIBS) $(PTHREAD_LIBS) $(LIBS)' \
	$(TEST_SHELL) $(srcdir)/tests/fuzz/run
.PHONY: fuzz

# ---------------------------------------------------------------- distribution
EXTRA_DIST = \
	$(srcdir)/scenes/*.nsc \
	$(srcdir)/scenes/*.inc \
	grammar/nsc.ebnf \
	$(srcdir)/tests/*.sh \
	tests/tap-run \
	tests/seed-sweep \
	tests/README.md \
	tests/bad_input.txt \
	tests/lsan.supp \
	tests/golden \
	$(srcdir)/tests/povray/*.nsc \
	tests/language \
	tests/isosurface \
	tests/roundtrip \
	tests/surfaces \
	tests/mesh \
	tests/vdb \
	tests/limits \
	tests/fuzz/README.md \
	tests/fuzz/run \
	tests/fuzz/corpus \
	doc/povray-differences.md \
	doc/scale-out.md \
	doc/render-piece.sh \
	doc/media-pair.png \
	bench/homogeneous_cloud.nsc \
	bench/homogeneous_cloud.sh \
	bench/procedural_cloud.nsc \
	bench/procedural_cloud.sh \
	bench/grid_vs_constant.sh \
	bench/paper-table \
	bench/assets \
	bench/many_spheres \
	bench/many_spheres.pov \
	bench/paper_cloud.nsc.in \
	bench/paper_bunny.nsc.in \
	bench/refs \
	bench/scaling \
	bench/vs-povray \
	bench/scaleout \
	bench/scaleout.pov \
	bench/dense_cloud.nsc \
	bench/dense_cloud_3lights.nsc \
	bench/thin_cloud.nsc \
	bench/corpus \
	bench/media-sheet \
	bench/RESULTS.md \
	bootstrap \
	.ci/run \
	README.md

# ---------------------------------------------------------------- benchmarks (not tests)
# Speed against error, printed as figures: see bench/homogeneous_cloud.sh.
bench: nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/homogeneous_cloud.sh ./nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/procedural_cloud.sh ./nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/grid_vs_constant.sh ./nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/scaling ./nullray$(EXEEXT)

# The paper's comparison (about 10 minutes on 2 cores with its cached references).
paper-table: nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/paper-table ./nullray$(EXEEXT)
# Time to 1 % relative RMSE against POV-Ray (several minutes; needs povray).
assets: nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/assets ./nullray$(EXEEXT)

vs-povray: nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/vs-povray ./nullray$(EXEEXT)

# ---------------------------------------------------------------- seed sweep (not a test)
# How often each statistical test fails a correct renderer: every test of NR_SWEEP_BINS (or
# those matching NR_SWEEP_TESTS, cmocka's * and ? pattern) run once per seed NR_SEED=1..SEEDS,
# JOBS programs at a time; prints each test's failures and a 95 % bound on its rate. About an
# hour at 200 seeds on two cores; tests/README.md records the figures.
SEEDS = 200
JOBS = 2
NR_SWEEP_BINS = tests/test_render tests/hard/test_hard tests/test_sampling
NR_SWEEP_TESTS =
seed-sweep: $(NR_SWEEP_BINS)
	$(SHELL) $(srcdir)/tests/seed-sweep -n $(SEEDS) -j $(JOBS) -t '$(NR_SWEEP_TESTS)' $(NR_SWEEP_BINS)
# POV-Ray's example scenes through --check: the corpus figure and its blockers (bench/corpus).
corpus: nullray$(EXEEXT)
	$(SHELL) $(srcdir)/bench/corpus ./nullray$(EXEEXT)
.PHONY: bench paper-table assets vs-povray seed-sweep corpus
