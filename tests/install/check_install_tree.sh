#!/usr/bin/env bash
# check_install_tree.sh BUILD_DIR APP_ID GUI(ON|OFF) PRIVATE_QWT(ON|OFF)
# Installs BUILD_DIR into a temporary prefix (cmake --install) and checks what a package and a
# desktop need of the tree: the executables, the private Qwt found through the explorer's
# RUNPATH and nowhere else, the desktop entry with its icon and executable, the icons, the
# metainfo and the man pages. Each failure says what was expected.
set -uo pipefail
build=$1 id=$2 gui=$3 private_qwt=$4
prefix=$(mktemp -d "${TMPDIR:-/tmp}/stickslip-install.XXXXXX")
trap 'rm -rf -- "$prefix"' EXIT
failures=0
fail() { printf 'FAIL: %s\n' "$*"; failures=$((failures + 1)); }
expect_file() { [[ -f $prefix/$1 ]] || fail "expected the installed file <prefix>/$1"; }

if ! cmake --install "$build" --prefix "$prefix" >"$prefix.log" 2>&1; then
    cat "$prefix.log"; rm -f "$prefix.log"
    echo "FAIL: cmake --install $build --prefix $prefix failed"; exit 1
fi
rm -f "$prefix.log"

expect_file bin/stickslip
[[ -x $prefix/bin/stickslip ]] || fail "expected bin/stickslip to be executable"
expect_file share/man/man1/stickslip.1
out=$("$prefix/bin/stickslip" --version 2>&1) || fail "installed stickslip --version failed: $out"
[[ $out == "stickslip "* ]] || fail "expected 'stickslip <version>' from the installed stickslip, got '$out'"

if [[ $gui == ON ]]; then
    exe=$prefix/bin/stickslip-explorer
    [[ -x $exe ]] || fail "expected bin/stickslip-explorer to be executable"
    expect_file share/man/man1/stickslip-explorer.1
    expect_file "share/applications/$id.desktop"
    expect_file "share/metainfo/$id.metainfo.xml"
    expect_file "share/icons/hicolor/scalable/apps/$id.svg"
    for size in 48 128 256; do
        png="share/icons/hicolor/${size}x${size}/apps/$id.png"
        expect_file "$png"
        if [[ -f $prefix/$png ]]; then
            dims=$(file -b "$prefix/$png")
            [[ $dims == *"PNG image data, $size x $size"* ]] ||
                fail "expected $png to be a $size x $size PNG, file(1) says: $dims"
        fi
    done
    desktop=$prefix/share/applications/$id.desktop
    if [[ -f $desktop ]]; then
        icon=$(sed -n 's/^Icon=//p' "$desktop" | head -n1)
        [[ $icon == "$id" ]] || fail "expected Icon=$id in the desktop entry, got Icon=$icon"
        execname=$(sed -n 's/^Exec=//p' "$desktop" | head -n1 | awk '{print $1}')
        [[ -x $prefix/bin/$execname ]] || fail "expected the desktop entry's Exec ($execname) in <prefix>/bin"
        grep -q '^Categories=.*Education;.*Science;.*Physics;' "$desktop" ||
            fail "expected Categories with Education;Science;Physics; in the desktop entry"
    fi
    runpath=$(readelf -d "$exe" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]/\2/p')
    [[ $runpath == '$ORIGIN/../lib/stickslip' ]] ||
        fail "expected the explorer's RUNPATH \$ORIGIN/../lib/stickslip, got '$runpath'"
    qwt=$(ldd "$exe" | awk '/libqwt/ {print $3}')
    [[ -n $qwt && $qwt != "not" ]] && qwt=$(realpath -m "$qwt")
    if [[ $private_qwt == ON ]]; then
        [[ -f $prefix/lib/stickslip/libqwt.so.6 || -L $prefix/lib/stickslip/libqwt.so.6 ]] ||
            fail "expected the private Qwt <prefix>/lib/stickslip/libqwt.so.6"
        [[ $qwt == "$(realpath "$prefix")/lib/stickslip/"* ]] ||
            fail "expected ldd to resolve libqwt from <prefix>/lib/stickslip, got '${qwt:-not found}'"
        [[ ! -e $prefix/lib/stickslip/libqwt.so ]] ||
            fail "expected no development link libqwt.so in the private folder"
    fi
    # Nothing in the system's library path: the only libraries are in lib/stickslip/.
    stray=$(find "$prefix" -name '*.so*' ! -path "$prefix/lib/stickslip/*" | sed "s|^$prefix/||")
    [[ -z $stray ]] || fail "expected libraries only in lib/stickslip/, found: $stray"
    # The installed explorer runs headless from the tree (Qwt loaded through its RUNPATH).
    png=$prefix/phase.png
    if ! QT_QPA_PLATFORM=offscreen "$exe" --export "$png" --view phase-xv --size 400x300 \
            >/dev/null 2>"$prefix/err.txt"; then
        fail "the installed stickslip-explorer --export failed: $(cat "$prefix/err.txt")"
    elif [[ $(file -b "$png") != *"PNG image data, 400 x 300"* ]]; then
        fail "expected a 400 x 300 PNG from the installed explorer's --export"
    fi
fi

if [[ $failures -gt 0 ]]; then
    echo "install tree: $failures check(s) failed; the tree:"
    (cd "$prefix" && find . -type f -o -type l | sort)
    exit 1
fi
echo "install tree: all checks passed ($(cd "$prefix" && find . -type f -o -type l | wc -l) files)"
