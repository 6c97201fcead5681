#!/bin/sh
# make test: install into a scratch DESTDIR, then build programs against the
# installed headers, libraries and pkg-config file, as a user of the library
# would:
#  - cc use.c $(pkg-config --cflags --libs sampling): linked to the shared
#    library (NEEDED libsampling.so.MAJOR, the soname), run from the DESTDIR;
#  - pkg-config --static --libs with -static: the archive, fully static (or,
#    without a static libc, the archive and a dynamic libc);
#  - the headers as strict C99 (-pedantic-errors) and C++11 (-pedantic-errors);
#    the version macros agree with each other, with smp_version(), with the
#    pkg-config version and with the installed file names, and
#    SMP_ONE_MINUS_EPSILON is the largest double below 1.
# Then make uninstall must leave no file behind.
set -e
CC=${CC:-cc}
CXX=${CXX:-c++}
dest=$(mktemp -d "${TMPDIR:-/tmp}/smpinst.XXXXXX")
trap 'rm -rf "$dest"' EXIT
fail() { echo "install-check: $*"; exit 1; }
${MAKE:-make} --no-print-directory -s install DESTDIR="$dest" PREFIX=/usr/local >/dev/null
libdir="$dest/usr/local/lib"
cat > "$dest/use.c" <<'C'
#include <sampling.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
int main(void)
{
    struct smp_params p;
    smp_sampler *s;
    char v[32];
    double x;
    smp_params_default(&p);
    p.dims = 1;
    if (smp_sampler_create("vdc", &p, &s) != SMP_OK)
        return 1;
    x = smp_sampler_value(s, 3, 0);
    smp_sampler_free(s);
    if (x != 0.75)
        return 2;
    snprintf(v, sizeof v, "%d.%d.%d", SMP_VERSION_MAJOR, SMP_VERSION_MINOR, SMP_VERSION_PATCH);
    if (strcmp(v, SMP_VERSION) != 0 || strcmp(smp_version(), SMP_VERSION) != 0)
        return 3;
#ifndef NO_LIBM   /* the static link: libm only where the library needs it */
    if (SMP_ONE_MINUS_EPSILON != nextafter(1.0, 0.0) || !(SMP_ONE_MINUS_EPSILON < 1.0))
        return 4;
#endif
    /* a whole set (sqrt, sincos in the library) */
    p.dims = 2;
    p.n = 64;
    if (smp_sampler_create("bridson", &p, &s) != SMP_OK)
        return 5;
    x = smp_sampler_value(s, 63, 1);
    smp_sampler_free(s);
    if (!(x >= 0 && x < 1))
        return 6;
    /* the pixel samplers (sampling/pixel.h): the grid at 1 spp is the pixel
     * centre; a domain's draw and a camera sample from sobol */
    {
        struct smp_pixel_params pp;
        struct smp_pixel_domain root, child;
        struct smp_camera_sample cs;
        smp_pixel_sampler *ps;
        double u[4];
        smp_pixel_params_default(&pp);
        pp.width = 4;
        pp.height = 3;
        pp.spp = 1;
        pp.dims = 5;
        if (smp_pixel_sampler_create("grid", &pp, &ps) != SMP_OK)
            return 7;
        smp_pixel_camera_sample(ps, NULL, 2, 1, 0, &cs);
        x = smp_pixel_sample(ps, 3, 2, 0, 1);
        smp_pixel_sampler_free(ps);
        if (x != 0.5 || cs.film[0] != 2.5 || cs.film[1] != 1.5 || cs.weight != 1.0)
            return 8;
        pp.spp = 16;
        if (smp_pixel_sampler_create("sobol", &pp, &ps) != SMP_OK)
            return 9;
        root = smp_pixel_domain_root(ps, 1, 2, 5);
        child = smp_pixel_domain_new(&root, 42);
        smp_pixel_draw(&child, 4, u);
        smp_pixel_sampler_free(ps);
        if (!(u[0] >= 0 && u[0] < 1 && u[3] >= 0 && u[3] < 1))
            return 10;
    }
    printf("%s\n", SMP_VERSION);
    return 0;
}
C
pkgc() { PKG_CONFIG_PATH="$libdir/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$dest" pkg-config "$@" sampling; }
cflags=$(pkgc --cflags)
libs=$(pkgc --libs)
slibs=$(pkgc --libs --static)

# The file names, the soname and the pkg-config version come from the header.
version=$(pkgc --modversion)
major=${version%%.*}
for f in "libsampling.so.$version" "libsampling.so.$major" libsampling.so libsampling.a; do
    [ -e "$libdir/$f" ] || fail "$f not installed"
done
[ "$(readlink "$libdir/libsampling.so.$major")" = "libsampling.so.$version" ] || fail "libsampling.so.$major is not a link to libsampling.so.$version"
[ "$(readlink "$libdir/libsampling.so")" = "libsampling.so.$version" ] || fail "libsampling.so is not a link to libsampling.so.$version"
readelf -d "$libdir/libsampling.so.$version" | grep -q "(SONAME).*\[libsampling.so.$major\]" ||
    fail "libsampling.so.$version: soname is not libsampling.so.$major"

# (a) The dynamic link, as pkg-config says, with nothing added (use.c calls
# nextafter itself, hence its -lm).
$CC -std=c99 -pedantic-errors -Wall -Wextra -Werror $cflags "$dest/use.c" $libs -lm -o "$dest/use"
readelf -d "$dest/use" | grep -q "(NEEDED).*\[libsampling.so.$major\]" || fail "use: not linked to libsampling.so.$major"
out=$(LD_LIBRARY_PATH="$libdir" "$dest/use") || fail "use (shared library) failed"
[ "$out" = "$version" ] || fail "use printed '$out', pkg-config says $version"
# A program of the library's calls only: pkg-config --libs alone links it.
printf '#include <sampling.h>\nint main(void) { return smp_radical_inverse(2, 1) == 0.5 ? 0 : 1; }\n' > "$dest/min.c"
$CC -std=c99 -pedantic-errors -Wall -Wextra -Werror $cflags "$dest/min.c" $libs -o "$dest/min"
LD_LIBRARY_PATH="$libdir" "$dest/min" || fail "min (shared library) failed"

# (b) The static link: pkg-config --static, fully static when libc.a is there
# (the library's libm from Libs.private alone: use.c calls no libm itself).
if $CC -std=c99 -pedantic-errors -Wall -Wextra -Werror -static -DNO_LIBM $cflags "$dest/use.c" $slibs -o "$dest/use-static" 2>"$dest/static.err"; then
    static="fully static"
    readelf -d "$dest/use-static" 2>/dev/null | grep -q NEEDED && fail "use-static: has NEEDED entries"
else
    static="static libsampling (no static libc: $(head -n 1 "$dest/static.err"))"
    $CC -std=c99 -pedantic-errors -Wall -Wextra -Werror -DNO_LIBM $cflags "$dest/use.c" \
        "$libdir/libsampling.a" $(echo "$slibs" | sed 's/-lsampling//') -o "$dest/use-static"
    readelf -d "$dest/use-static" | grep -q 'libsampling' && fail "use-static: linked to the shared library"
fi
out=$(env -u LD_LIBRARY_PATH "$dest/use-static") || fail "use-static failed"
[ "$out" = "$version" ] || fail "use-static printed '$out'"

# The headers as C++11, pedantic, against the shared library.
if command -v "$CXX" >/dev/null 2>&1; then
    cp "$dest/use.c" "$dest/use.cc"
    $CXX -std=c++11 -pedantic-errors -Wall -Wextra -Werror $cflags "$dest/use.cc" $libs -lm -o "$dest/usecc"
    out=$(LD_LIBRARY_PATH="$libdir" "$dest/usecc") || fail "usecc (C++) failed"
    [ "$out" = "$version" ] || fail "usecc printed '$out'"
    cxx="C++11 -pedantic-errors"
else
    cxx="no C++ compiler, C++ skipped"
fi

${MAKE:-make} --no-print-directory -s uninstall DESTDIR="$dest" PREFIX=/usr/local >/dev/null
left=$(find "$dest/usr" ! -type d 2>/dev/null | wc -l)
[ "$left" -eq 0 ] || fail "uninstall left $left files: $(find "$dest/usr" ! -type d | head -n 3)"
echo "install-check: make install/uninstall of libsampling $version (.so.$major, .a, pkg-config): shared link ok, $static ok, C99 and $cxx use of the headers ok"
