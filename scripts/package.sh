#!/usr/bin/env bash
# Builds the Debian package: configures build-package/ (Release, CMAKE_INSTALL_PREFIX=/usr, no
# benchmarks), builds what is installed and runs `cpack -G DEB`. The package's Depends are
# computed from the binaries (dpkg-shlibdeps); Qwt for Qt 6 travels inside it, in
# /usr/lib/stickslip (Debian 12 packages Qwt for Qt 5 only). Prints the .deb's path last.
#
#   scripts/package.sh                 build-package/stickslip-explorer_<version>_<arch>.deb
#   scripts/package.sh --try-install   and then, as root: apt install it, run the installed
#                                      programs, check that Qwt loads from /usr/lib/stickslip,
#                                      and apt purge it again (the machine stays as it was)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

try_install=0
for arg in "$@"; do
    case $arg in
        --try-install) try_install=1 ;;
        *) echo "package.sh: unknown argument '$arg' (expected --try-install)" >&2; exit 2 ;;
    esac
done

deps_out="$(bash scripts/install-deps.sh)"
QWT_PREFIX="$(printf '%s\n' "$deps_out" | sed -n 's/^QWT_PREFIX=//p' | tail -n 1)"
[[ -n $QWT_PREFIX ]] || { echo "package.sh: install-deps.sh did not report a Qwt prefix" >&2; exit 1; }

BUILD_DIR="$ROOT/build-package"
echo "package.sh: configuring $BUILD_DIR (Release, prefix /usr, QWT_ROOT=$QWT_PREFIX)" >&2
# CMAKE_SKIP_INSTALL_ALL_DEPENDENCY: cpack installs what is built below, not every test.
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
    -DQWT_ROOT="$QWT_PREFIX" -DSTICKSLIP_BENCHMARKS=OFF -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON >&2
echo "package.sh: building the installed targets" >&2
cmake --build "$BUILD_DIR" -j"$(nproc)" --target stickslip stickslip-explorer stickslip_icons >&2
echo "package.sh: cpack -G DEB" >&2
rm -f "$BUILD_DIR"/*.deb
(cd "$BUILD_DIR" && cpack -G DEB >&2)
deb=$(find "$BUILD_DIR" -maxdepth 1 -name '*.deb' | head -n1)
[[ -n $deb ]] || { echo "package.sh: cpack wrote no .deb" >&2; exit 1; }
echo "package.sh: Depends: $(dpkg-deb -f "$deb" Depends)" >&2

if [[ $try_install -eq 1 ]]; then
    [[ $(id -u) -eq 0 ]] || { echo "package.sh: --try-install needs root (apt install)" >&2; exit 1; }
    name=$(dpkg-deb -f "$deb" Package)
    if dpkg-query -W -f='${db:Status-Status}' "$name" 2>/dev/null | grep -qx installed; then
        echo "package.sh: $name is already installed; not touching it" >&2; exit 1
    fi
    echo "package.sh: apt install $deb" >&2
    # No Recommends: only what the package needs, all of it present where it was built.
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$deb" >&2
    failures=0
    check() {  # check DESCRIPTION COMMAND...: runs COMMAND, counts a failure
        local what=$1; shift
        if "$@" >&2; then echo "package.sh: ok: $what" >&2
        else echo "package.sh: FAILED: $what" >&2; failures=$((failures + 1)); fi
    }
    png=/tmp/stickslip-package-check.png
    check "stickslip tables runs from /usr/bin" sh -c '/usr/bin/stickslip tables >/dev/null'
    check "stickslip-explorer --export works offscreen" env QT_QPA_PLATFORM=offscreen \
        /usr/bin/stickslip-explorer --export "$png" --view phase-xv --size 640x400
    check "the export is a 640 x 400 PNG" sh -c "file '$png' | grep -q 'PNG image data, 640 x 400'"
    check "ldd resolves Qwt from /usr/lib/stickslip" sh -c \
        "ldd /usr/bin/stickslip-explorer | awk '/libqwt/ {print \$3}' | xargs realpath | grep -q '^/usr/lib/stickslip/libqwt'"
    check "the desktop entry validates" desktop-file-validate /usr/share/applications/io.github.stickslip.Explorer.desktop
    check "the metainfo validates" appstreamcli validate --no-net /usr/share/metainfo/io.github.stickslip.Explorer.metainfo.xml
    check "man finds both pages" man -w stickslip stickslip-explorer
    rc=$failures
    rm -f /tmp/stickslip-package-check.png
    # purge, not remove: no "rc" entry is left in dpkg's database.
    echo "package.sh: apt purge $name" >&2
    DEBIAN_FRONTEND=noninteractive apt-get purge -y "$name" >&2
    [[ $rc -eq 0 ]] || { echo "package.sh: the installed package failed a check" >&2; exit 1; }
    echo "package.sh: installed, checked and removed again" >&2
fi
echo "$deb"
