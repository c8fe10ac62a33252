#!/usr/bin/env bash
# check_package.sh BUILD_DIR APP_ID PRIVATE_QWT(ON|OFF)
# Builds the Debian package of BUILD_DIR with cpack into a temporary folder (the package's
# prefix is /usr whatever BUILD_DIR's CMAKE_INSTALL_PREFIX is) and checks its file list, its
# control fields and that its Depends were computed from the binaries.
set -uo pipefail
build=$1 id=$2 private_qwt=$3
out=$(mktemp -d "${TMPDIR:-/tmp}/stickslip-package.XXXXXX")
trap 'rm -rf -- "$out"' EXIT
failures=0
fail() { printf 'FAIL: %s\n' "$*"; failures=$((failures + 1)); }

if ! cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out" >"$out/cpack.log" 2>&1; then
    cat "$out/cpack.log"; echo "FAIL: cpack -G DEB failed"; exit 1
fi
deb=$(find "$out" -maxdepth 1 -name '*.deb' | head -n1)
[[ -n $deb ]] || { cat "$out/cpack.log"; echo "FAIL: cpack wrote no .deb into $out"; exit 1; }
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) kB)"

files=$(dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|')
for f in /usr/bin/stickslip /usr/bin/stickslip-explorer \
         "/usr/share/applications/$id.desktop" "/usr/share/metainfo/$id.metainfo.xml" \
         "/usr/share/icons/hicolor/scalable/apps/$id.svg" \
         "/usr/share/icons/hicolor/48x48/apps/$id.png" "/usr/share/icons/hicolor/128x128/apps/$id.png" \
         "/usr/share/icons/hicolor/256x256/apps/$id.png" \
         /usr/share/man/man1/stickslip.1 /usr/share/man/man1/stickslip-explorer.1; do
    # Man pages may be stored compressed.
    grep -qxF -e "$f" -e "$f.gz" <<<"$files" || fail "expected $f in the package (dpkg-deb -c)"
done
if [[ $private_qwt == ON ]]; then
    grep -qE '^/usr/lib/stickslip/libqwt\.so\.6' <<<"$files" ||
        fail "expected the private Qwt /usr/lib/stickslip/libqwt.so.6* in the package"
fi
stray=$(grep -E '^/usr/lib/' <<<"$files" | grep -vE '^/usr/lib/(stickslip/.*|stickslip/)?$' || true)
[[ -z $stray ]] || fail "expected no library outside /usr/lib/stickslip/, found: $stray"

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# The package names of Depends, without versions: "libc6 (>= 2.35), libqt6core6 (>= 6.4.0)".
names=$(sed -e 's/([^)]*)//g' -e 's/|/,/g' <<<"$depends" | tr ',' '\n' | tr -d ' ')
for lib in libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6 libc6 libstdc++6; do
    grep -qxF "$lib" <<<"$names" ||
        fail "expected $lib in Depends (computed by dpkg-shlibdeps), got: $depends"
done
grep -q qwt <<<"$depends" && fail "expected no qwt package in Depends (Qwt is private), got: $depends"
[[ $(dpkg-deb -f "$deb" Section) == science ]] || fail "expected Section: science"
[[ -n $(dpkg-deb -f "$deb" Maintainer) ]] || fail "expected a Maintainer field"
[[ $(dpkg-deb -f "$deb" Package) == stickslip-explorer ]] || fail "expected Package: stickslip-explorer"
description=$(dpkg-deb -f "$deb" Description)
grep -q 'limit cycle' <<<"$description" || fail "expected a Description that says what it is, got: $description"
# Control-file syntax: every continuation line starts with one space, no list separators leaked.
tail -n +2 <<<"$description" | grep -qv '^ ' && fail "expected every Description continuation line to start with a space"
grep -q ';A;' <<<"$description" && fail "expected the Description's words separated by spaces, got: $description"

if [[ $failures -gt 0 ]]; then
    echo "package: $failures check(s) failed; dpkg-deb -c:"; printf '%s\n' "$files"; exit 1
fi
echo "package: all checks passed"
