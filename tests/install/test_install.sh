#!/bin/sh
# test_install.sh MAKE BUILD CC PYTHON NLOPT_FOUND -- `make test-install`:
#  1. BUILD as built, installed into a scratch DESTDIR (prefix /usr): a
#     consumer built with the installed phf.pc alone runs against the shared
#     and the static library; with NLopt (NLOPT_FOUND = yes) the plugin is
#     installed, a consumer built with phf-nlopt.pc alone registers its
#     optimisers, and the Python bindings on the installed libphf.so see
#     them (skipped without numpy).
#  2. Flags changes rebuild: a fresh build dir built at the default
#     capacities, then again with CPPFLAGS=$CAPS, reports the new capacities
#     and sizes (its phf_get_capacities(), phf_sizeof_*()); a third run with
#     the same flags compiles nothing.
#  3. That build installed: the installed phf_config.h carries $CAPS, the
#     pkg-config consumer sees the library's layouts (PHF_LAYOUT_MATCHES()),
#     a consumer compiled with the source tree's headers (the defaults) is
#     caught by PHF_LAYOUT_MATCHES() at run time, one compiled against the
#     installed headers with another -D fails to compile; the bindings on
#     it size their mirrors at 128 obstacles.
set -u
make=$1; build=$2; cc=$3; python=$4; nlopt=$5
CAPS="-DPHF_MAX_OBSTACLES=128 -DPHF_MAX_SLOTS=12"
root=$(pwd)
b=$(cd "$build" && pwd)
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "  ok   $1"; }
fail() { failed=$((failed + 1)); echo "  FAIL $1"; }
log=$b/install-test.log; : > "$log"
# pkg-config on the installation in DESTDIR $1 (prefix /usr), its own .pc files only.
pc() { d=$1; shift; PKG_CONFIG_SYSROOT_DIR=$d PKG_CONFIG_LIBDIR=$d/usr/lib/pkgconfig pkg-config "$@"; }

# consumers DESTDIR LABEL EXPECT: tests/install/use_phf.c built with pkg-config
# only, run against the shared and the static library; its first line must
# contain EXPECT.
consumers() {
    d=$1; label=$2; expect=$3
    for kind in shared static; do
        if [ $kind = shared ]; then libs=$(pc "$d" --libs phf); else libs="$d/usr/lib/libphf.a"; fi
        exe=$d/use_phf_$kind
        # shellcheck disable=SC2046
        if ! $cc -std=c99 tests/install/use_phf.c $(pc "$d" --cflags phf) $libs -lm -o "$exe" >>"$log" 2>&1; then
            fail "$label: pkg-config consumer ($kind) does not build (see $log)"; continue
        fi
        out=$(LD_LIBRARY_PATH=$d/usr/lib "$exe" 2>&1); rc=$?
        echo "$out" >> "$log"
        case "$out" in
            *"$expect"*) [ $rc = 0 ] && ok "$label: pkg-config consumer ($kind): $(echo "$out" | head -1)" \
                                     || fail "$label: pkg-config consumer ($kind) exits $rc: $out" ;;
            *) fail "$label: pkg-config consumer ($kind) does not see '$expect': $out" ;;
        esac
    done
}

# plugin DESTDIR LABEL: the NLopt plugin installed and usable from C.
plugin() {
    d=$1; label=$2
    for f in lib/libphf_nlopt.so lib/libphf_nlopt.a include/phf/phf_nlopt.h lib/pkgconfig/phf-nlopt.pc; do
        [ -f "$d/usr/$f" ] || { fail "$label: $f not installed"; return; }
    done
    # shellcheck disable=SC2046
    if $cc -std=c99 tests/install/use_phf_nlopt.c $(pc "$d" --cflags --libs phf-nlopt) -o "$d/use_phf_nlopt" >>"$log" 2>&1; then
        out=$(LD_LIBRARY_PATH=$d/usr/lib "$d/use_phf_nlopt" 2>&1) && ok "$label: plugin installed, phf-nlopt.pc consumer: $out" \
            || fail "$label: phf-nlopt.pc consumer: $out"
    else fail "$label: phf-nlopt.pc consumer does not build (see $log)"; fi
}

# bindings DESTDIR LABEL EXPECT: the Python bindings on the installed
# libphf.so print "PHF_MAX_OBSTACLES N plugin PATH optimizers NAMES..."; that
# must contain EXPECT.
bindings() {
    d=$1; label=$2; expect=$3
    if ! $python -c 'import numpy' 2>/dev/null; then echo "  SKIP $label: Python bindings (no numpy)"; return; fi
    out=$(env -u PHF_NLOPT_LIBRARY -u PHF_CAPACITIES PHF_LIBRARY="$d/usr/lib/libphf.so" PYTHONPATH="$root/bindings/python" \
          $python -c 'import phf, phf._lib as L; print("PHF_MAX_OBSTACLES", L.CAPACITIES["PHF_MAX_OBSTACLES"], "plugin", phf.PLUGIN_PATH, "optimizers", " ".join(phf.optimizers()))' 2>&1)
    case "$out" in *"$expect"*) ok "$label: Python bindings on the installed libphf.so: $out" ;;
                   *) fail "$label: Python bindings on the installed libphf.so do not see '$expect': $out" ;; esac
}

# probe BUILDDIR: what that build's libphf.a reports about itself.
probe() {
    $cc -std=c99 -I"$root/include" tests/install/probe.c "$1/lib/libphf.a" -lm -o "$1/probe" >>"$log" 2>&1 && "$1/probe"
}

echo "== 1. $build installed (DESTDIR $b/install)"
d=$b/install
rm -rf "$d"
if $make -s BUILD="$build" install PREFIX=/usr DESTDIR="$d" >>"$log" 2>&1; then
    consumers "$d" "default install" "in libphf"
    if [ "$nlopt" = yes ]; then
        plugin "$d" "default install"
        bindings "$d" "default install" "plugin $d/usr/lib/libphf_nlopt.so optimizers mhpsga hpsga mhpsga-div hpsga-div nlopt:"
    else
        [ ! -e "$d/usr/lib/libphf_nlopt.so" ] && echo "  SKIP NLopt plugin: NLopt not found by pkg-config (apt-get install libnlopt-dev)" \
            || fail "libphf_nlopt.so installed without NLopt"
        bindings "$d" "default install" "plugin None optimizers mhpsga"
    fi
else fail "make install (see $log)"; fi

echo "== 2. a build with CPPFLAGS changed after a default build ($CAPS)"
c=$b/install-caps
rm -rf "$c"
if $make -s BUILD="$c" CPPFLAGS= lib >>"$log" 2>&1; then
    before=$(probe "$c")
    case "$before" in "max_obstacles 64 max_slots 8 "*) ok "default build: $before" ;;
                      *) fail "default build reports '$before'" ;; esac
else fail "make BUILD=$c lib (see $log)"; before=; fi
$make -s BUILD="$c" CPPFLAGS="$CAPS" lib >>"$log" 2>&1 || fail "make BUILD=$c CPPFLAGS='$CAPS' lib (see $log)"
after=$(probe "$c")
case "$after" in
    "max_obstacles 128 max_slots 12 "*) [ "${after#* scenario}" != "${before#* scenario}" ] \
        && ok "rebuilt with CPPFLAGS='$CAPS': $after" || fail "sizes unchanged after the rebuild: $after" ;;
    *) fail "after make CPPFLAGS='$CAPS' the library still reports '$after' (objects not rebuilt)" ;;
esac
touch "$c/marker"; sleep 1
$make -s BUILD="$c" CPPFLAGS="$CAPS" lib >>"$log" 2>&1
newer=$(find "$c/obj" "$c/lib" "$c/include" -newer "$c/marker" -type f)
[ -z "$newer" ] && ok "the same flags again: nothing rebuilt" || fail "the same flags again rebuilt: $(echo $newer)"

echo "== 3. that build installed (DESTDIR $c/root)"
d=$c/root
if $make -s BUILD="$c" CPPFLAGS="$CAPS" install PREFIX=/usr DESTDIR="$d" >>"$log" 2>&1; then
    grep -q '^#define PHF_MAX_OBSTACLES 128$' "$d/usr/include/phf/phf_config.h" \
        && grep -q '^#define PHF_MAX_SLOTS 12$' "$d/usr/include/phf/phf_config.h" \
        && ok "installed phf_config.h has PHF_MAX_OBSTACLES 128, PHF_MAX_SLOTS 12" \
        || fail "installed phf_config.h does not carry $CAPS"
    consumers "$d" "install with $CAPS" "PHF_MAX_OBSTACLES 128 here, 128 in libphf"
    # The source tree's headers (capacities at their defaults) against the installed library.
    if $cc -std=c99 -I"$root/include" tests/install/use_phf.c "$d/usr/lib/libphf.a" -lm -o "$d/use_phf_mismatched" >>"$log" 2>&1; then
        out=$("$d/use_phf_mismatched" 2>&1); rc=$?
        [ $rc = 3 ] && ok "a consumer with other headers is caught by PHF_LAYOUT_MATCHES(): $(echo "$out" | tail -1)" \
                    || fail "a consumer with other headers exits $rc: $out"
    else fail "mismatched consumer does not build (see $log)"; fi
    # shellcheck disable=SC2046
    if out=$($cc -std=c99 $(pc "$d" --cflags phf) -DPHF_MAX_OBSTACLES=64 -c tests/install/use_phf.c -o "$d/x.o" 2>&1); then
        fail "a consumer with -DPHF_MAX_OBSTACLES=64 compiles against headers of a 128 library"
    else
        case "$out" in *"built with PHF_MAX_OBSTACLES 128"*) ok "a consumer with -DPHF_MAX_OBSTACLES=64 gets the #error" ;;
                       *) fail "a consumer with -DPHF_MAX_OBSTACLES=64 fails for another reason: $out" ;; esac
    fi
    bindings "$d" "install with $CAPS" "PHF_MAX_OBSTACLES 128 plugin"
else fail "make install with CPPFLAGS='$CAPS' (see $log)"; fi

echo "install: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
