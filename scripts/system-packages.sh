#!/usr/bin/env sh
# System packages for headless rendering (MuJoCo through EGL: Mesa's software rasteriser on a
# machine without a GPU). Installs only what is missing; does nothing on a machine that has them.
set -eu
PACKAGES="libegl1 libopengl0 libgl1-mesa-dri"
missing=""
for p in $PACKAGES; do
    dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if ! command -v apt-get >/dev/null 2>&1; then
    echo "hcm-swim: rendering needs$missing (EGL + Mesa); install them with your package manager" >&2
    exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && SUDO="sudo"
echo "hcm-swim: installing$missing for headless rendering" >&2
$SUDO apt-get update -qq && $SUDO apt-get install -y -qq $missing >/dev/null
