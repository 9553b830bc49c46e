#!/usr/bin/env bash
# Debian packages for the virtual screen (Xvfb) that the GUI tests and
# screenshots need, Node.js for the web tests, and Chromium with its WebDriver for
# the web player's tests in a real browser. Installs them with apt-get
# when run as root and any is missing; otherwise says what to install.
set -euo pipefail
PKGS="chromium chromium-driver xvfb xauth libxcb-cursor0 libxkbcommon-x11-0 libxcb-icccm4 libxcb-keysyms1 libxcb-image0 libxcb-render-util0 libxcb-xinerama0 libxcb-shape0 libgl1 libegl1"
missing=""
if command -v dpkg-query >/dev/null 2>&1; then
  for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
elif ! command -v Xvfb >/dev/null 2>&1; then
  missing="$PKGS"
fi
# Node.js and npm run the glTF validator on the exported files (web/package.json);
# a machine that has them from elsewhere keeps its own
if ! command -v npm >/dev/null 2>&1; then
  missing="$missing nodejs npm"
fi
if [ -z "$missing" ]; then
  exit 0
fi
if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
else
  echo "note: the virtual-screen packages are missing:$missing" >&2
  echo "      install them (sudo apt-get install$missing) for the GUI tests" >&2
  if [ "${CI:-}" = "true" ]; then
    exit 1
  fi
fi
