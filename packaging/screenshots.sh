#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders the README's screenshots from a build: each workspace under Xvfb in a fresh settings
# folder, the Control workspace connected to the simulated hand (its Live, Bus monitor and
# Health tabs), the Design workspace in German, and the Recordings workspace with a speed
# test's log, then that log's measured strokes drawn on the Design workspace. Needs xvfb-run (xvfb) and import (imagemagick).
# usage: bash packaging/screenshots.sh [build-dir] [out-dir]
set -euo pipefail
build=${1:-build/dev}
out=$(realpath -m "${2:-resources/screenshots}")
app="$build/app/studio/dextra-studio"
[ -x "$app" ] || { echo "screenshots.sh: no $app; build dextra-studio first" >&2; exit 1; }
mkdir -p "$out"

shot() { # name, seconds to settle, environment and arguments…
    local name=$1 settle=$2
    shift 2
    local config
    config=$(mktemp -d)
    if [ -n "${TAB:-}" ]; then # the Control tab to open, as the app remembers the last one
        mkdir -p "$config/Dextra"
        printf '[control]\ntab=%s\nmonitorOn=true\n' "$TAB" >"$config/Dextra/Dextra Studio.conf"
    fi
    XDG_CONFIG_HOME="$config" xvfb-run -a -s "-screen 0 1600x1000x24" env "$@" sh -c '
        "$0" "$@" & pid=$!
        sleep '"$settle"'
        import -window root "'"$out/$name.png"'"
        kill $pid' "$app" "${ARGS[@]}"
    rm -rf "$config"
    echo "wrote $out/$name.png"
}

ARGS=(--workspace design); shot design-workspace 4 LC_ALL=C.UTF-8
ARGS=(--workspace control --connect sim); shot control-workspace 6 LC_ALL=C.UTF-8
TAB=monitor shot control-bus-monitor 6 LC_ALL=C.UTF-8
TAB=health shot control-health 12 LC_ALL=C.UTF-8
ARGS=(--workspace play); shot play-workspace 4 LC_ALL=C.UTF-8
# A recording to reopen: the Fig. 9 speed test on the simulated hand, logged.
log=$(mktemp -d)/speedtest.csv
"$build/app/cli/dextra-cli" speedtest --port sim --trials 5 --log "$log" >/dev/null
ARGS=(--workspace recordings "$log"); shot recordings-workspace 6 LC_ALL=C.UTF-8
ARGS=(--show-on-design "$log"); shot as-built-on-design 6 LC_ALL=C.UTF-8
rm -rf "$(dirname "$log")"
ARGS=(--workspace design); shot design-workspace-de 4 LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8
