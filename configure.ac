# configure.ac for nullray: a volume renderer (this stage: the scene parser).
#
# Regenerate with `autoreconf -fi` (or just run ./bootstrap). The third-party macros this
# file uses (AX_PTHREAD, AX_CXX_COMPILE_STDCXX, PKG_*) are committed under m4/, so autoreconf
# works without autoconf-archive installed; pkg.m4 still ships with pkgconf.
#
# Every dependency that is missing stops configure with the Debian package to install.

AC_PREREQ([2.69])
AC_INIT([nullray], [0.1.0])
AC_CONFIG_SRCDIR([src/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
# The C tests run under tap-driver.sh and the shell tests under test-driver. Once LOG_DRIVER is
# overridden automake stops installing test-driver by itself, so ask for both explicitly.
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AC_REQUIRE_AUX_FILE([test-driver])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror color-tests])
AM_SILENT_RULES([yes])

dnl A clear message at autoreconf time when pkg.m4 (from pkgconf) is not installed.
m4_ifndef([PKG_PROG_PKG_CONFIG],
  [m4_fatal([PKG_PROG_PKG_CONFIG is undefined: install pkgconf (or run ./bootstrap), then rerun autoreconf -fi])])

# ---------------------------------------------------------------- compilers and tools
AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
# Makefile.am compiles C with -std=c17 (AM_CFLAGS); make sure the compiler takes it.
AC_MSG_CHECKING([whether $CC accepts -std=c17])
nr_save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -std=c17"
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[_Static_assert(1, "c11");]], [[]])],
  [AC_MSG_RESULT([yes])],
  [AC_MSG_RESULT([no])
   AC_MSG_ERROR([$CC does not accept -std=c17: install gcc >= 8 (Debian package build-essential)])])
CFLAGS=$nr_save_CFLAGS

AC_PROG_CXX
AC_LANG_PUSH([C++])
AC_MSG_CHECKING([whether the C++ compiler $CXX works])
AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <vector>]], [[std::vector<int> v(3); return (int)v.size() - 3;]])],
  [AC_MSG_RESULT([yes])],
  [AC_MSG_RESULT([no])
   AC_MSG_ERROR([no working C++ compiler: install g++ (Debian package build-essential)])])
AC_LANG_POP([C++])
AX_CXX_COMPILE_STDCXX([17], [noext], [mandatory])

AM_PROG_AR
AC_PROG_RANLIB
AC_PROG_AWK
AC_PROG_MKDIR_P

# The shell tests (tests/*.sh) are bash scripts; they run as `$(TEST_SHELL) tests/x.sh`.
AC_PATH_PROG([TEST_SHELL], [bash])
AS_IF([test -z "$TEST_SHELL"], [AC_MSG_ERROR([bash not found: install bash])])

# ---------------------------------------------------------------- sanitizers
# SAN_FLAGS builds the always-present sanitized tests (tests/*_san). --enable-sanitizers adds
# the same flags to CFLAGS, CXXFLAGS and LDFLAGS for the whole build.
# To force the sanitized tests off: ./configure nr_cv_cc_sanitizers=no
SAN_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
AC_SUBST([SAN_FLAGS])

AC_CACHE_CHECK([whether $CC can build sanitized (ASan+UBSan) programs], [nr_cv_cc_sanitizers],
  [nr_save_CFLAGS=$CFLAGS
   nr_save_LDFLAGS=$LDFLAGS
   CFLAGS="$CFLAGS $SAN_FLAGS"
   LDFLAGS="$LDFLAGS $SAN_FLAGS"
   AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <stdlib.h>]],
                                   [[char *p = malloc(4); p[0] = 1; int r = p[0] - 1; free(p); return r;]])],
     [nr_cv_cc_sanitizers=yes], [nr_cv_cc_sanitizers=no])
   CFLAGS=$nr_save_CFLAGS
   LDFLAGS=$nr_save_LDFLAGS])
AM_CONDITIONAL([HAVE_SANITIZERS], [test "x$nr_cv_cc_sanitizers" = xyes])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers],
    [build everything with -fsanitize=address,undefined (adds SAN_FLAGS to CFLAGS, CXXFLAGS and LDFLAGS)])],
  [], [enable_sanitizers=no])
AS_IF([test "x$enable_sanitizers" = xyes],
  [AS_IF([test "x$nr_cv_cc_sanitizers" != xyes],
     [AC_MSG_ERROR([--enable-sanitizers: $CC cannot link with $SAN_FLAGS: install libasan8 and libubsan1 (gcc) or libclang-rt-14-dev (clang)])])
   CFLAGS="$CFLAGS $SAN_FLAGS"
   CXXFLAGS="$CXXFLAGS $SAN_FLAGS"
   LDFLAGS="$LDFLAGS $SAN_FLAGS"])

# ---------------------------------------------------------------- libraries
AX_PTHREAD([], [AC_MSG_ERROR([pthreads not found: install libc6-dev (Debian package build-essential)])])

AC_SEARCH_LIBS([sqrt], [m], [],
  [AC_MSG_ERROR([libm (sqrt) not found: install libc6-dev (Debian package build-essential)])])

PKG_PROG_PKG_CONFIG([0.29])
AS_IF([test -z "$PKG_CONFIG"],
  [AC_MSG_ERROR([pkg-config not found: install pkgconf (or run ./bootstrap)])])

PKG_CHECK_MODULES([OPENEXR], [OpenEXR >= 3.1], [],
  [AC_MSG_ERROR([OpenEXR >= 3.1 not found: install libopenexr-dev (or run ./bootstrap)])])

# OpenEXR's only .pc module lists the C++ libraries. nullray is C and needs just the C core
# (openexr.h, libOpenEXRCore-3_1): keep the module's CFLAGS, link the core library alone.
nr_save_CPPFLAGS=$CPPFLAGS
nr_save_LDFLAGS=$LDFLAGS
nr_save_LIBS=$LIBS
nr_exr_libdirs=`$PKG_CONFIG --libs-only-L OpenEXR`
nr_exr_core=`$PKG_CONFIG --libs-only-l OpenEXR | tr ' ' '\n' | sed -n 's/^-l\(OpenEXRCore.*\)$/\1/p'`
CPPFLAGS="$CPPFLAGS $OPENEXR_CFLAGS"
LDFLAGS="$LDFLAGS $nr_exr_libdirs"
LIBS=
AC_CHECK_HEADER([openexr.h], [],
  [AC_MSG_ERROR([OpenEXR C API (openexr.h) not found: install libopenexr-dev >= 3.1 (or run ./bootstrap)])])
AC_SEARCH_LIBS([exr_start_write], [$nr_exr_core OpenEXRCore-3_1 OpenEXRCore], [],
  [AC_MSG_ERROR([OpenEXR C core library (libOpenEXRCore) not found: install libopenexr-dev >= 3.1 (or run ./bootstrap)])])
OPENEXRCORE_LIBS="$nr_exr_libdirs $LIBS"
CPPFLAGS=$nr_save_CPPFLAGS
LDFLAGS=$nr_save_LDFLAGS
LIBS=$nr_save_LIBS
AC_SUBST([OPENEXRCORE_LIBS])

PKG_CHECK_MODULES([FREETYPE], [freetype2], [],
  [AC_MSG_ERROR([FreeType not found (the text object reads fonts with it): install libfreetype-dev (or run ./bootstrap)])])

PKG_CHECK_MODULES([PNG], [libpng >= 1.6], [],
  [AC_MSG_ERROR([libpng >= 1.6 not found: install libpng-dev (or run ./bootstrap)])])

# The mesh loader (src/shim_openmesh.cc) reads OBJ, PLY, OFF and STL through OpenMesh.
PKG_CHECK_MODULES([OPENMESH], [openmesh >= 8.0], [],
  [AC_MSG_ERROR([OpenMesh >= 8.0 not found: install libopenmesh-dev (or run ./bootstrap)])])

# OpenVDB has no pkg-config module: check its header and library with the C++ compiler. Its
# headers include Boost's; the library needs TBB and Imath named on the link line.
AC_LANG_PUSH([C++])
AC_CHECK_HEADER([openvdb/openvdb.h], [],
  [AC_MSG_ERROR([OpenVDB headers not found: install libopenvdb-dev and libboost-dev (or run ./bootstrap)])])
nr_save_LIBS=$LIBS
LIBS="-lopenvdb -ltbb -lImath-3_1 $LIBS"
AC_MSG_CHECKING([whether OpenVDB links])
AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <openvdb/openvdb.h>]], [[openvdb::initialize();]])],
  [AC_MSG_RESULT([yes])],
  [AC_MSG_RESULT([no])
   AC_MSG_ERROR([OpenVDB does not link with -lopenvdb -ltbb -lImath-3_1: install libopenvdb-dev (or run ./bootstrap)])])
LIBS=$nr_save_LIBS
AC_LANG_POP([C++])
OPENVDB_LIBS="-lopenvdb -ltbb -lImath-3_1"
AC_SUBST([OPENVDB_LIBS])

PKG_CHECK_MODULES([CMOCKA], [cmocka >= 1.1], [],
  [AC_MSG_ERROR([cmocka >= 1.1 not found (needed by make check): install libcmocka-dev (or run ./bootstrap)])])

# ---------------------------------------------------------------- output
AC_CONFIG_FILES([Makefile])
AC_OUTPUT

AC_MSG_NOTICE([
  nullray $PACKAGE_VERSION
    CC:              $CC
    CXX:             $CXX
    CFLAGS:          $CFLAGS
    LDFLAGS:         $LDFLAGS
    sanitizers:      $enable_sanitizers (whole build), sanitized tests: $nr_cv_cc_sanitizers
    OpenEXR core:    $OPENEXRCORE_LIBS
])
