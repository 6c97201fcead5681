#!/bin/sh
# make test: install into a scratch DESTDIR, then build a program against the
# installed header, library and pkg-config file, as a user of the library would;
# the public header must also compile as strict C99 and as C++.  Removes it all.
set -e
CC=${CC:-cc}
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
${MAKE:-make} --no-print-directory -s install DESTDIR="$dest" PREFIX=/usr/local >/dev/null
cat > "$dest/use.c" <<'C'
#include <sampling.h>
#include <stdio.h>
int main(void)
{
    struct smp_params p;
    smp_sampler *s;
    smp_params_default(&p);
    p.dims = 1;
    if (smp_sampler_create("vdc", &p, &s) != SMP_OK)
        return 1;
    double v = smp_sampler_value(s, 3, 0);
    smp_sampler_free(s);
    return v == 0.75 ? 0 : 1;
}
C
pc="$dest/usr/local/lib/pkgconfig"
cflags=$(PKG_CONFIG_PATH="$pc" PKG_CONFIG_SYSROOT_DIR="$dest" pkg-config --cflags sampling)
libs=$(PKG_CONFIG_PATH="$pc" PKG_CONFIG_SYSROOT_DIR="$dest" pkg-config --libs --static sampling)
$CC -std=c99 -pedantic -Wall -Wextra -Werror $cflags "$dest/use.c" $libs -o "$dest/use"
"$dest/use"
if command -v c++ >/dev/null 2>&1; then
    printf '#include <sampling.h>\nint main() { return smp_sampler_list_count() ? 0 : 1; }\n' > "$dest/use.cc"
    c++ -std=c++11 -Wall -Wextra -Werror $cflags -x c++ "$dest/use.cc" -x none $libs -o "$dest/usecc"
    "$dest/usecc"
fi
${MAKE:-make} --no-print-directory -s uninstall DESTDIR="$dest" PREFIX=/usr/local >/dev/null
left=$(find "$dest/usr" -type f 2>/dev/null | wc -l)
[ "$left" -eq 0 ] || { echo "install-check: uninstall left $left files"; exit 1; }
echo "install-check: make install/uninstall, pkg-config, C99 and C++ use of the header: ok"
