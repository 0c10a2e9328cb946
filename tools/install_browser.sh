#!/usr/bin/env bash
# Install the headless browser that tests/browser/ drives: Debian's `chromium`
# package, at /usr/bin/chromium. Playwright's own browser download does not work
# on this project's machines (no network beyond the package registries), so the
# tests launch this binary through `executable_path` and this script is the only
# install step. Quiet no-op when the browser is already there.
#
# Usage: bash tools/install_browser.sh   (as root, or with sudo available)
set -euo pipefail

if [[ -x /usr/bin/chromium ]]; then
    exit 0
fi

if ! command -v apt-get > /dev/null; then
    echo "install_browser: apt-get not found; install Chromium at /usr/bin/chromium by hand." >&2
    exit 1
fi

sudo_cmd=()
if [[ "$(id -u)" -ne 0 ]]; then
    sudo_cmd=(sudo)
fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends chromium

/usr/bin/chromium --version
