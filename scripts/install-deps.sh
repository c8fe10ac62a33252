#!/usr/bin/env bash
# Install the build dependencies of stickslip (Debian/Ubuntu).
#
#  * apt packages: only the missing ones are installed (sudo is used for apt
#    when not running as root).
#  * Qwt for Qt 6: the system package libqwt-qt6-dev when the platform has one,
#    otherwise Qwt 6.3.0 is built from source into a per-user cache:
#        ${STICKSLIP_QWT_PREFIX:-${XDG_CACHE_HOME:-$HOME/.cache}/stickslip/qwt-6.3.0-qt6}
#    A complete cache (library + headers + stamp file) is reused as is.
#
# Progress goes to stderr; the last line on stdout is
#     QWT_PREFIX=<prefix>
# (/usr for the system package), which scripts/build.sh passes to CMake as
# -DQWT_ROOT. Full logs of the Qwt build are kept in <prefix>/logs/.
#
# The Qwt source comes from the orig tarball Debian's archive carries for its
# "sid" suite, fetched through the mirror the machine's apt sources already
# use, with private apt state (the system apt configuration is not touched).
# See docs in /work/shared/docs/dependencies.md for the background.
set -euo pipefail

readonly QWT_VERSION=6.3.0
readonly QWT_TARBALL="qwt_${QWT_VERSION}.orig.tar.bz2"
readonly QWT_SHA256=dcb085896c28aaec5518cbc08c0ee2b4e60ada7ac929d82639f6189851a6129a
readonly QWT_STAMP_NAME=.stickslip-qwt-stamp

readonly APT_PACKAGES=(
    qt6-base-dev qt6-base-dev-tools qt6-svg-dev libqt6opengl6-dev
    libeigen3-dev libbenchmark-dev libgif-dev
    cmake g++ make pkg-config
    xvfb xauth
    # tests/install and tests/fuzz: the validators of the desktop entry and the metainfo, the
    # package tools, clang 14 with libFuzzer's runtime (scripts/fuzz.sh); scripts/bench_report.py
    desktop-file-utils appstream dpkg-dev file clang-14 libclang-rt-14-dev python3
)
# Extra tools needed only when Qwt has to be built from the tarball.
readonly QWT_BUILD_PACKAGES=(bzip2)

QWT_PREFIX_DEFAULT="${XDG_CACHE_HOME:-$HOME/.cache}/stickslip/qwt-${QWT_VERSION}-qt6"
QWT_PREFIX="${STICKSLIP_QWT_PREFIX:-$QWT_PREFIX_DEFAULT}"

CLEANUP_DIRS=()
cleanup() {
    local d
    for d in "${CLEANUP_DIRS[@]}"; do rm -rf -- "$d"; done
}
trap cleanup EXIT

log()  { printf 'install-deps: %s\n' "$*" >&2; }
die()  { printf 'install-deps: ERROR: %s\n' "$*" >&2; exit 1; }

# Print the tail of a log file (on failure).
show_log_tail() {
    local file=$1
    if [[ -f $file ]]; then
        printf 'install-deps: ---- last 40 lines of %s ----\n' "$file" >&2
        tail -n 40 "$file" >&2
        printf 'install-deps: ---- end of %s ----\n' "$file" >&2
    fi
}

# Run a command with all output going to a log file; on failure show the tail.
run_logged() {
    local logfile=$1; shift
    if ! "$@" >>"$logfile" 2>&1; then
        log "command failed: $*"
        show_log_tail "$logfile"
        return 1
    fi
}

# ---------------------------------------------------------------------------
# privileges for apt
# ---------------------------------------------------------------------------
SUDO=()
if [[ $(id -u) -ne 0 ]]; then
    SUDO=(sudo)
fi

# Make sure apt can be run as root (asks for the sudo password up front, on
# the terminal, rather than inside a command whose output goes to a log).
check_root_access() {
    [[ ${#SUDO[@]} -eq 0 ]] && return 0
    command -v sudo >/dev/null 2>&1 ||
        die "need root to install $* (not root and sudo is not installed)"
    sudo -v || die "sudo failed; cannot install $*"
}

as_root() {
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive "$@"
}

pkg_installed() {
    [[ $(dpkg-query -W -f='${db:Status-Status}' "$1" 2>/dev/null || true) == installed ]]
}

APT_UPDATED=0
apt_install() {
    # $@: packages to install (all of them known to be missing)
    [[ $# -gt 0 ]] || return 0
    local logdir="${XDG_CACHE_HOME:-$HOME/.cache}/stickslip"
    mkdir -p "$logdir"
    local logfile="$logdir/apt.log"
    : >"$logfile"
    log "apt: installing $* (log: $logfile)"
    check_root_access "$@"
    if [[ $APT_UPDATED -eq 0 ]]; then
        run_logged "$logfile" as_root apt-get update || die "apt-get update failed"
        APT_UPDATED=1
    fi
    run_logged "$logfile" as_root apt-get install -y "$@" || die "apt-get install failed"
}

install_missing_apt_packages() {
    local missing=() p
    for p in "$@"; do
        pkg_installed "$p" || missing+=("$p")
    done
    if [[ ${#missing[@]} -eq 0 ]]; then
        log "apt: all required packages present ($*)"
        return 0
    fi
    apt_install "${missing[@]}"
}

# ---------------------------------------------------------------------------
# Qwt
# ---------------------------------------------------------------------------
qwt_cache_complete() {
    local prefix=$1
    [[ -f $prefix/$QWT_STAMP_NAME ]] &&
        grep -qx "version=$QWT_VERSION" "$prefix/$QWT_STAMP_NAME" &&
        [[ -e $prefix/lib/libqwt.so ]] &&
        [[ -f $prefix/include/qwt.h ]] &&
        [[ -f $prefix/include/qwt_global.h ]]
}

apt_candidate() {
    local c
    c=$(apt-cache policy "$1" 2>/dev/null | awk '/Candidate:/ {print $2; exit}')
    [[ -n $c && $c != "(none)" ]] && printf '%s\n' "$c"
}

# The URIs of the machine's own apt sources (deb822 and one-line format),
# in order, the main archive before security/updates entries.
system_apt_uris() {
    local files=() f
    for f in /etc/apt/sources.list.d/*.sources; do [[ -f $f ]] && files+=("$f"); done
    {
        if [[ ${#files[@]} -gt 0 ]]; then
            awk '/^[ \t]*#/ {next}
                 tolower($1) == "uris:" {for (i = 2; i <= NF; i++) print $i}' "${files[@]}"
        fi
        for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
            [[ -f $f ]] || continue
            awk '/^[ \t]*deb(-src)?[ \t]/ {
                     i = 2
                     if ($i ~ /^\[/) { while (i <= NF && $i !~ /\]$/) i++; i++ }
                     if (i <= NF) print $i
                 }' "$f"
        done
    } | grep -v -E '^(cdrom|copy):' | awk '!seen[$0]++' |
        awk '/security|updates|backports/ {later[++n] = $0; next} {print}
             END {for (i = 1; i <= n; i++) print later[i]}'
}

# Download the Qwt orig tarball to $1 (verified against QWT_SHA256).
download_qwt_tarball() {
    local dest=$1 logfile=$2
    local aptdir uri dir url found=0
    aptdir=$(mktemp -d "${TMPDIR:-/tmp}/stickslip-apt.XXXXXX")
    CLEANUP_DIRS+=("$aptdir")
    chmod 755 "$aptdir"   # apt's download sandbox user must reach lists/partial
    mkdir -p "$aptdir/sources.list.d" "$aptdir/lists/partial" \
             "$aptdir/cache/archives/partial" "$aptdir/dl"
    if [[ $(id -u) -eq 0 ]] && id _apt >/dev/null 2>&1; then
        chown _apt "$aptdir/dl"
    fi
    local keyring=/usr/share/keyrings/debian-archive-keyring.gpg
    local aptopts=(
        -o Dir::Etc::SourceList=/dev/null
        -o Dir::Etc::SourceParts="$aptdir/sources.list.d"
        -o Dir::State::Lists="$aptdir/lists"
        -o Dir::Cache="$aptdir/cache"
    )
    local uris=()
    mapfile -t uris < <(system_apt_uris)
    [[ ${#uris[@]} -gt 0 ]] || die "no URIs found in the apt sources of this machine"

    for uri in "${uris[@]}"; do
        uri=${uri%/}
        {
            echo "Types: deb-src"
            echo "URIs: $uri"
            echo "Suites: sid"
            echo "Components: main"
            if [[ -f $keyring ]]; then echo "Signed-By: $keyring"; fi
        } >"$aptdir/sources.list.d/stickslip-sid-src.sources"
        rm -rf "${aptdir:?}/lists/"*_Sources* "${aptdir:?}/lists/"*Release*
        log "Qwt: reading the sid source index (log: $logfile)"
        echo "### apt-get update (sid deb-src, private state) for one source URI" >>"$logfile"
        if ! apt-get "${aptopts[@]}" update >>"$logfile" 2>&1; then
            echo "### update failed for this URI, trying the next one" >>"$logfile"
            continue
        fi
        # Directory: of the source record that carries our tarball.
        dir=$(apt-cache "${aptopts[@]}" showsrc qwt 2>>"$logfile" |
            awk -v f="$QWT_TARBALL" -v h="$QWT_SHA256" '
                /^$/ { if (hit && d != "") { print d; exit } hit = 0; d = ""; next }
                /^Directory:/ { d = $2 }
                index($0, h) && index($0, f) { hit = 1 }
                END { if (hit && d != "") print d }' | head -n1)
        if [[ -z $dir ]]; then
            echo "### $QWT_TARBALL not listed in this source index" >>"$logfile"
            continue
        fi
        url="$uri/$dir/$QWT_TARBALL"
        log "Qwt: downloading $QWT_TARBALL"
        echo "### apt-helper download-file $url" >>"$logfile"
        if /usr/lib/apt/apt-helper "${aptopts[@]}" download-file "$url" \
                "$aptdir/dl/$QWT_TARBALL" "SHA256:$QWT_SHA256" >>"$logfile" 2>&1; then
            found=1
            break
        fi
        echo "### download failed for this URI" >>"$logfile"
    done
    if [[ $found -ne 1 ]]; then
        show_log_tail "$logfile"
        die "could not download $QWT_TARBALL through the configured apt sources"
    fi
    if ! echo "$QWT_SHA256  $aptdir/dl/$QWT_TARBALL" | sha256sum -c --status -; then
        die "SHA256 mismatch for $QWT_TARBALL"
    fi
    mv -f "$aptdir/dl/$QWT_TARBALL" "$dest"
}

build_qwt() {
    local prefix=$1
    case $prefix in
        /*) ;;
        *) die "the Qwt prefix must be an absolute path: $prefix" ;;
    esac
    [[ $prefix =~ [[:space:]] ]] && die "the Qwt prefix must not contain whitespace (qmake): $prefix"

    local work="${prefix%/}.build"
    local logs="$prefix/logs"
    mkdir -p "$prefix" "$logs" "$work"
    rm -f "$prefix/$QWT_STAMP_NAME"
    local t0=$SECONDS

    local tarball="$work/$QWT_TARBALL"
    if [[ -f $tarball ]] && echo "$QWT_SHA256  $tarball" | sha256sum -c --status -; then
        log "Qwt: reusing downloaded $tarball"
    else
        rm -f "$tarball"
        : >"$logs/download.log"
        download_qwt_tarball "$tarball" "$logs/download.log"
    fi

    log "Qwt: unpacking"
    rm -rf "$work/src"
    mkdir -p "$work/src"
    tar -xjf "$tarball" -C "$work/src" --strip-components=1

    # Configure: no designer plugin, examples, playground or tests;
    # install into the cache prefix.
    local cfg="$work/src/qwtconfig.pri"
    local esc_prefix
    esc_prefix=$(printf '%s' "$prefix" | sed -e 's/[\\|&]/\\&/g')
    sed -i -E \
        -e 's|^([[:space:]]*QWT_INSTALL_PREFIX[[:space:]]*=).*$|\1 '"$esc_prefix"'|' \
        -e 's/^([[:space:]]*QWT_CONFIG[[:space:]]*\+=[[:space:]]*(QwtDesigner|QwtExamples|QwtPlayground|QwtTests)[[:space:]]*)$/#\1/' \
        "$cfg"
    if grep -E '^[[:space:]]*QWT_CONFIG[[:space:]]*\+=[[:space:]]*(QwtDesigner|QwtExamples|QwtPlayground|QwtTests)[[:space:]]*$' "$cfg" >/dev/null ||
       ! grep -qF "QWT_INSTALL_PREFIX = $prefix" "$cfg"; then
        die "could not edit $cfg as expected (unknown Qwt layout?)"
    fi

    local qmake
    qmake=$(command -v qmake6 || true)
    [[ -n $qmake ]] || qmake=/usr/lib/qt6/bin/qmake
    [[ -x $qmake ]] || die "qmake6 not found (is qt6-base-dev-tools installed?)"

    local jobs
    jobs=$(nproc 2>/dev/null || echo 2)
    log "Qwt: building $QWT_VERSION with $(basename "$qmake") ($jobs jobs; logs in $logs/)"
    : >"$logs/qmake.log"; : >"$logs/make.log"; : >"$logs/install.log"
    (cd "$work/src" && run_logged "$logs/qmake.log" "$qmake" qwt.pro) ||
        die "qmake failed"
    (cd "$work/src" && run_logged "$logs/make.log" make -j"$jobs") ||
        die "building Qwt failed"
    log "Qwt: installing into $prefix"
    (cd "$work/src" && run_logged "$logs/install.log" make install) ||
        die "installing Qwt failed"

    [[ -e $prefix/lib/libqwt.so && -f $prefix/include/qwt.h ]] ||
        die "Qwt installed, but $prefix/lib/libqwt.so or $prefix/include/qwt.h is missing"

    {
        echo "version=$QWT_VERSION"
        echo "sha256=$QWT_SHA256"
        echo "qt=$("$qmake" -query QT_VERSION 2>/dev/null || echo unknown)"
        echo "built=$(date -u +%Y-%m-%dT%H:%M:%SZ)"
    } >"$prefix/$QWT_STAMP_NAME"
    rm -rf "$work"
    log "Qwt: built and installed in $((SECONDS - t0)) s"
}

setup_qwt() {
    if pkg_installed libqwt-qt6-dev; then
        log "Qwt: using the system package libqwt-qt6-dev"
        QWT_PREFIX=/usr
        return 0
    fi
    if qwt_cache_complete "$QWT_PREFIX"; then
        log "Qwt: reusing the cache in $QWT_PREFIX"
        return 0
    fi
    local cand
    if cand=$(apt_candidate libqwt-qt6-dev); then
        log "Qwt: the system offers libqwt-qt6-dev $cand"
        apt_install libqwt-qt6-dev
        QWT_PREFIX=/usr
        return 0
    fi

    log "Qwt: no libqwt-qt6-dev package on this system; building Qwt $QWT_VERSION from source"
    install_missing_apt_packages "${QWT_BUILD_PACKAGES[@]}"
    mkdir -p "$(dirname "$QWT_PREFIX")"
    # Serialise concurrent runs (e.g. two builds started at once).
    exec 9>"${QWT_PREFIX%/}.lock"
    if ! flock -n 9; then
        log "Qwt: another install-deps run is building Qwt; waiting for it"
        flock 9
    fi
    if qwt_cache_complete "$QWT_PREFIX"; then
        log "Qwt: reusing the cache in $QWT_PREFIX (built by the other run)"
    else
        build_qwt "$QWT_PREFIX"
    fi
    exec 9>&-
}

main() {
    command -v dpkg-query >/dev/null 2>&1 || die "this script supports Debian/Ubuntu (dpkg/apt) only"
    install_missing_apt_packages "${APT_PACKAGES[@]}"
    setup_qwt
    log "Qwt prefix: $QWT_PREFIX"
    printf 'QWT_PREFIX=%s\n' "$QWT_PREFIX"
}

main "$@"
