#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs a command on a fresh X server of WIDTHxHEIGHT (Xvfb) with a window manager (Openbox), as a projector's
# desktop: the window gets a real frame, real focus and real key and mouse events, and its size is what the window
# manager allows. Usage: on_x_display.sh WIDTHxHEIGHT COMMAND [ARGS...]. Both servers end with the command.
set -euo pipefail
size=$1
shift

for tool in Xvfb openbox xprop; do
  command -v "$tool" >/dev/null || { echo "on_x_display: $tool is not installed (scripts/setup.sh)" >&2; exit 1; }
done

runtime=$(mktemp -d)
xvfb_pid=""
wm_pid=""
cleanup() {
  [ -n "$wm_pid" ] && kill "$wm_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$runtime"
}
trap cleanup EXIT

# -displayfd: the server picks a free display number and writes it, so parallel runs never collide.
exec 3>"$runtime/display"
Xvfb -displayfd 3 -screen 0 "${size}x24" -dpi 96 -nolisten tcp -noreset >"$runtime/xvfb.log" 2>&1 &
xvfb_pid=$!
exec 3>&-
for _ in $(seq 100); do
  [ -s "$runtime/display" ] && break
  sleep 0.05
done
[ -s "$runtime/display" ] || { echo "on_x_display: Xvfb did not start:" >&2; cat "$runtime/xvfb.log" >&2; exit 1; }
export DISPLAY=":$(head -n1 "$runtime/display")"
# In the sanitizer build: the X keyboard library's own overread is suppressed (tests/sanitizers/asan.supp), and
# leaks are not checked on a real X display, where Qt's xcb platform and libdbus keep buffers for the process's
# life; the same window is leak-checked on the offscreen platform by gui_tests.
if [ -n "${ASAN_OPTIONS:-}" ]; then
  export ASAN_OPTIONS="$ASAN_OPTIONS:suppressions=$(cd "$(dirname "$0")/../sanitizers" && pwd)/asan.supp:detect_leaks=0"
fi

# Openbox's own configuration, not the user's: nothing of a desktop's session is needed.
XDG_CONFIG_HOME="$runtime" openbox --sm-disable >"$runtime/openbox.log" 2>&1 &
wm_pid=$!
# The window manager is there when it has named itself on the root window (EWMH).
for _ in $(seq 100); do
  xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q "window id" && break
  sleep 0.05
done
xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q "window id" ||
  { echo "on_x_display: openbox did not start:" >&2; cat "$runtime/openbox.log" >&2; exit 1; }

export QT_QPA_PLATFORM=xcb
status=0
"$@" || status=$?
exit "$status"
