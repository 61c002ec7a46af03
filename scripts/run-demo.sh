#!/bin/sh
# SPDX-License-Identifier: MIT
# The classroom demo: installs and builds (scripts/setup.sh), then opens the workbench on a display,
# or, without one (an ssh session, CI), runs the same demo in the terminal.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec ./build/bin/crawlerlab "$@"
fi
echo "No display (\$DISPLAY and \$WAYLAND_DISPLAY are unset): running the terminal demo instead." >&2
exec ./build/bin/crawlerlab-cli learn crawler:flat --gamma 0.95 --steps 2000
