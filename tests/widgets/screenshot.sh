#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders a screenshot of the Dextra Studio main window to a PNG under Xvfb.
# Usage: tests/widgets/screenshot.sh [build-dir] [out.png] [design.json]
# Needs xvfb-run (package xvfb) and ImageMagick's import (package imagemagick).
set -eu
BUILD=${1:-build-gui}
OUT=${2:-dextra-studio.png}
DESIGN=${3:-}
APP="$BUILD/app/studio/dextra-studio"
[ -x "$APP" ] || { echo "no $APP: build the dextra-studio target first" >&2; exit 1; }
OUT_ABS=$(realpath -m "$OUT")
# A fresh settings folder, so the window opens in its default layout.
export XDG_CONFIG_HOME=$(mktemp -d)
trap 'rm -rf "$XDG_CONFIG_HOME"' EXIT
xvfb-run -a -s "-screen 0 1400x900x24" sh -c "
    \"$APP\" $DESIGN &
    pid=\$!
    sleep 4
    import -window root \"$OUT_ABS\"
    kill \$pid
"
echo "wrote $OUT_ABS"
