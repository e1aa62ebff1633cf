#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's set-up commands on a fresh Debian 12 machine:
#   bash packaging/dev.sh run    install what is missing, build, launch dextra-studio
#   bash packaging/dev.sh test   install what is missing, build, run the whole ctest suite
#   bash packaging/dev.sh asan   the same suite built with AddressSanitizer and UBSan (preset asan:
#                                -O1, halts on the first finding; no benchmarks, no fuzzers)
#   bash packaging/dev.sh fuzz [SECONDS]   every libFuzzer harness for SECONDS each (default 600)
#   bash packaging/dev.sh packages   print the package list, one a line (the ctest
#                                    dependencies_complete checks the build needs nothing else)
# All are idempotent: packages already present are not touched, the build is incremental.
# run and test use the CMake preset in DEXTRA_PRESET (default dev); the ctest readme_run_command
# runs `run` on the preset it was built with.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

# Build and test dependencies, all Debian 12 packages, installed with --no-install-recommends:
# what a package only Recommends must be listed here itself (Qt6Charts' CMake config needs
# Qt6OpenGL's, from libqt6opengl6-dev). fonts-wqy-microhei: the Chinese interface's glyphs.
packages=(
    build-essential cmake ninja-build pkg-config git file dpkg-dev appstream desktop-file-utils
    qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-serialport-dev qt6-charts-dev qt6-svg-dev
    qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-qpa-plugins qt6-translations-l10n libgl-dev
    libeigen3-dev libnlopt-cxx-dev libgtest-dev libgmock-dev libbenchmark-dev
    libdxflib-dev openscad libmujoco-dev libqhull-dev liburdfdom-tools
    clang libclang-rt-14-dev
    fontconfig fonts-wqy-microhei
)

install_missing() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "dev.sh: installing ${missing[*]}"
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    "${sudo[@]}" apt-get update -q
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

preset=${DEXTRA_PRESET:-dev}

# Configures and builds $preset; sets build_dir to the folder the preset put the build in, as
# CMake reports it (the preset decides, not this script).
build() {
    local log
    log=$(mktemp)
    if ! cmake --preset "$preset" 2>&1 | tee "$log"; then
        rm -f "$log"
        return 1
    fi
    build_dir=$(sed -n 's/^-- Build files have been written to: //p' "$log" | tail -n 1)
    rm -f "$log"
    if [ -z "$build_dir" ]; then
        echo "dev.sh: cmake --preset $preset did not say where it wrote the build" >&2
        return 1
    fi
    cmake --build --preset "$preset" --parallel "$(nproc)"
}

case "${1:-}" in
    run)
        install_missing
        build
        shift
        # Where the build put the program (app/studio/CMakeLists.txt writes it at configure time).
        studio=$(cat "$build_dir/dextra-studio.path")
        exec "$studio" "$@"
        ;;
    test)
        install_missing
        build
        # Widget tests need no display: they run on Qt's offscreen platform.
        QT_QPA_PLATFORM=offscreen ctest --preset "$preset" --parallel "$(nproc)"
        ;;
    asan)
        install_missing
        cmake --preset asan
        cmake --build --preset asan --parallel "$(nproc)"
        QT_QPA_PLATFORM=offscreen ctest --preset asan --parallel "$(nproc)"
        ;;
    fuzz)
        seconds=${2:-600}
        install_missing
        cmake --preset dev
        cmake --build --preset dev --target dextra_fuzzers
        failed=()
        for corpus in "$here"/tests/fuzz/corpus/*/; do
            target=$(basename "$corpus")
            echo "dev.sh: fuzzing $target for $seconds s"
            "$here/tests/fuzz/run-fuzzer.sh" "$here/build/dev/tests/fuzz/clang/$target" "$corpus" \
                "$here/build/dev/tests/fuzz/work" "$seconds" || failed+=("$target")
        done
        if [ ${#failed[@]} -gt 0 ]; then
            echo "dev.sh: ${failed[*]} failed; the inputs are build/dev/tests/fuzz/work/<target>-crash-*:" \
                 "add each to tests/fuzz/corpus/<target>/ with the fix" >&2
            exit 1
        fi
        ;;
    packages)
        printf '%s\n' "${packages[@]}"
        ;;
    *)
        echo "usage: bash packaging/dev.sh run|test|asan|fuzz [SECONDS]|packages" >&2
        exit 2
        ;;
esac
