#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders the PNG sizes of the application icon from its SVG (ImageMagick). The PNGs are
# committed, so building needs no renderer; run this after changing the SVG.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/linux"
for size in 16 24 32 48 64 128 256; do
    mkdir -p "icons/${size}x${size}"
    convert -background none -density 384 org.dextra.Studio.svg -resize "${size}x${size}" \
        "icons/${size}x${size}/org.dextra.Studio.png"
done
