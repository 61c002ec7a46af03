#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
#
# The Debian package as a user gets it (docs/packaging.md): CPack builds it from this build, `dpkg -x` unpacks it
# into a scratch root, and every program runs from there, with nothing of the build tree on its paths:
#  1. the package's control fields: the runtime packages it depends on, and the files it must hold;
#  2. crawlerlab-cli --version, and `solve preset:sutton-3.5` gives Sutton and Barto's v* (Figure 3.5: 24.4 in
#     A, 22.0 beside it) with the plugins loaded from the root;
#  3. the workbench offscreen: --version, --help-all without a display, --screenshot writes PNG pictures and
#     fails on a world it cannot open;
#  4. crawlerlab-vcrawler runs the installed firmware and answers Hello over its pseudo-terminal with the
#     version that firmware/app/config.h names;
#  5. the student template builds against the installed SDK and the installed CLI loads it;
#  6. appstreamcli validate, desktop-file-validate and lintian (no error) on what was packaged.
# usage: package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR VERSION LIBDIR GENERATOR CXX_COMPILER QT_DIR
set -euo pipefail
build=$1 source=$2 work=$3 version=$4 libdir=$5 generator=$6 cxx=$7 qt_dir=$8

fail() { echo "package test: FAIL: $*" >&2; exit 1; }
# Each step's start, with the processor time used so far (this shell and its children, user and system).
step() {
  times >"$work/times"  # in this shell: its children's user and system time on the last line
  echo "== $* ($(date +%T); processor time so far, user and system: $(tail -1 "$work/times"))"
}
vcrawler_pid=""
cleanup() { if [ -n "$vcrawler_pid" ]; then kill "$vcrawler_pid" 2>/dev/null || true; fi; }
trap cleanup EXIT

rm -rf "$work"
mkdir -p "$work/data" "$work/shots" "$work/runtime"
chmod 700 "$work/runtime"
root=$work/root
# Nothing from the user or the build: the plugin search path and the user's own plugin folder are the root's.
unset CRAWLERLAB_PLUGIN_PATH LD_LIBRARY_PATH
export XDG_DATA_HOME=$work/data XDG_CONFIG_HOME=$work/data XDG_RUNTIME_DIR=$work/runtime LANGUAGE=en LC_ALL=C.UTF-8

step "cpack"
cpack --config "$build/CPackConfig.cmake" -B "$work/package" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/package/crawlerlab_"$version"-*_*.deb)
[ -f "$deb" ] || fail "no crawlerlab_${version}-*.deb in $work/package"

step "1. control fields and contents of $(basename "$deb")"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for needed in libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 libqt6svg6 libqt6serialport6 libsimavr2 libc6 \
              python3 python3-numpy; do
  [[ ", $depends," == *", $needed "* || ", $depends," == *", $needed,"* ]] || fail "Depends lacks $needed: $depends"
done
dpkg -x "$deb" "$root"
for file in usr/bin/crawlerlab usr/bin/crawlerlab-cli usr/bin/crawlerlab-vcrawler \
            usr/lib/crawlerlab/firmware/crawlerlab-firmware.hex usr/lib/crawlerlab/firmware/crawlerlab-firmware.elf \
            usr/lib/crawlerlab/firmware/crawlerlab-firmware-10x10.hex \
            "usr/$libdir/cmake/CrawlerLab/CrawlerLabConfig.cmake" usr/include/crawlerlab/sdk/plugin/agent.h \
            usr/share/crawlerlab/templates/agent-plugin/CMakeLists.txt \
            usr/share/crawlerlab/assignments/value_iteration.assignment.json \
            usr/share/man/man1/crawlerlab.1.gz usr/share/man/man1/crawlerlab-cli.1.gz \
            usr/share/man/man1/crawlerlab-vcrawler.1.gz usr/share/applications/org.crawlerlab.CrawlerLab.desktop \
            usr/share/icons/hicolor/scalable/apps/org.crawlerlab.CrawlerLab.svg \
            usr/share/icons/hicolor/48x48/apps/org.crawlerlab.CrawlerLab.png usr/share/mime/packages/crawlerlab.xml \
            usr/share/doc/crawlerlab/copyright usr/share/doc/crawlerlab/changelog.Debian.gz; do
  [ -s "$root/$file" ] || fail "the package has no $file"
done
cli=$root/usr/bin/crawlerlab-cli
# The programs find the SDK library of the root through their RUNPATH, not one of the build.
sdk=$(realpath -m "$(ldd "$cli" | awk '/libcrawlerlab-sdk/ {print $3}')")
[[ "$sdk" == "$root/usr/$libdir/"* ]] || fail "crawlerlab-cli loads the SDK from '$sdk', not from the root"

step "2. crawlerlab-cli"
[ "$("$cli" --version)" = "crawlerlab-cli $version" ] || fail "crawlerlab-cli --version: $("$cli" --version)"
"$cli" plugins --json >"$work/plugins.json"
python3 - "$work/plugins.json" "$root/usr/$libdir/crawlerlab/plugins/" <<'EOF'
import json, sys
plugins = json.load(open(sys.argv[1]))["plugins"]
loaded = {p["id"]: p["file"] for p in plugins if p["status"] == "loaded"}
for wanted in ("gridworld", "valueiteration", "qlearning", "crawler"):
    if not loaded.get(wanted, "").startswith(sys.argv[2]):
        sys.exit(f"{wanted} is not loaded from {sys.argv[2]}: {plugins}")
EOF
"$cli" solve preset:sutton-3.5 --gamma 0.9 --json >"$work/solve.json"
python3 - "$work/solve.json" <<'EOF'
import json, sys
values = json.load(open(sys.argv[1]))["values"]
# Sutton and Barto (2018), Figure 3.5: v* of the gridworld with A and B, top row 22.0 24.4 22.0 19.4 17.5.
for col, expected in enumerate((22.0, 24.4, 22.0, 19.4, 17.5)):
    if abs(values[0][col] - expected) > 0.05:
        sys.exit(f"v*(0,{col}) = {values[0][col]}, the book has {expected}")
EOF

# The installed grader runs an installed assignment: the shipped Q-learning plugin passes the exploration task.
"$cli" grade "$root/usr/share/crawlerlab/assignments/exploration.assignment.json" \
      --algorithm "$root/usr/$libdir/crawlerlab/plugins/libcrawlerlab_qlearning.so" --json >"$work/grade.json" ||
  fail "grade the installed exploration assignment: $(cat "$work/grade.json")"
python3 - "$work/grade.json" <<'EOF'
import json, sys
report = json.load(open(sys.argv[1]))
if report["points"] != report["max_points"] or report["max_points"] == 0:
    sys.exit(f"the shipped Q-learning scores {report['points']} of {report['max_points']} on the exploration task")
EOF

step "3. the workbench offscreen"
gui=$root/usr/bin/crawlerlab
[ "$(QT_QPA_PLATFORM=offscreen "$gui" --version)" = "CrawlerLab $version" ] || fail "crawlerlab --version"
QT_QPA_PLATFORM=offscreen "$gui" --screenshot "$work/shots" >"$work/shots.txt" 2>"$work/shots.log" ||
  fail "crawlerlab --screenshot: $(cat "$work/shots.txt" "$work/shots.log")"
# --help-all, which --help and the man page list, prints Qt's options too and exits, with no display at all.
help_all=$(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM timeout 30 "$gui" --help-all 2>"$work/help-all.log") ||
  fail "crawlerlab --help-all did not exit 0: $(cat "$work/help-all.log")"
case $help_all in *--platform*) ;; *) fail "crawlerlab --help-all lists no Qt option: $help_all" ;; esac
# A screenshot run of a world that cannot be opened fails (2) and pictures nothing, not the default world.
rc=0
QT_QPA_PLATFORM=offscreen timeout 60 "$gui" --screenshot "$work/no-shots" --world preset:nope 2>"$work/nope.log" || rc=$?
[ "$rc" = 2 ] && [ ! -e "$work/no-shots" ] && grep -q "preset:nope: unknown preset" "$work/nope.log" ||
  fail "crawlerlab --screenshot --world preset:nope: rc $rc, $(cat "$work/nope.log")"
window=$work/shots/main-window.png
[ -s "$window" ] || fail "no $window among: $(cat "$work/shots.txt")"
[ "$(head -c 8 "$window" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$window is no PNG"

step "4. the virtual robot with the installed firmware"
link=$work/robot
"$root/usr/bin/crawlerlab-vcrawler" --pty "$link" 2>"$work/vcrawler.log" &
vcrawler_pid=$!
for _ in $(seq 100); do [ -e "$link" ] && break; sleep 0.05; done
[ -e "$link" ] || fail "crawlerlab-vcrawler made no $link: $(cat "$work/vcrawler.log")"
grep -q "firmware $root/usr/lib/crawlerlab/firmware/crawlerlab-firmware.elf" "$work/vcrawler.log" ||
  fail "crawlerlab-vcrawler does not run the installed firmware: $(cat "$work/vcrawler.log")"
"$cli" robot --port "$link" --json hello >"$work/hello.json" 2>"$work/hello.log" ||
  fail "robot hello: $(cat "$work/hello.log")"
firmware=$(sed -n 's/.*kFirmwareMajor = \([0-9]*\), kFirmwareMinor = \([0-9]*\), kFirmwarePatch = \([0-9]*\);.*/\1.\2.\3/p' \
           "$source/firmware/app/config.h")
python3 - "$work/hello.json" "$firmware" <<'EOF'
import json, sys
hello = json.loads(open(sys.argv[1]).read())
if hello["firmware"] != sys.argv[2] or (hello["rows"], hello["cols"]) != (5, 5):
    sys.exit(f"Hello says {hello}, expected firmware {sys.argv[2]} on a 5x5 grid")
EOF
kill "$vcrawler_pid"
wait "$vcrawler_pid" || fail "crawlerlab-vcrawler did not stop cleanly on SIGTERM: $(cat "$work/vcrawler.log")"
vcrawler_pid=""

step "5. the student template against the installed SDK"
template=$work/template
# Through ccache when there is one (the build's own compiles go through it too): the root is unpacked at the same
# path every time, so an unchanged SDK and template compile from the cache, and any change to a header, the
# template or the compiler compiles again. The link against the root's library and the load always happen.
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root/usr/share/crawlerlab/templates/agent-plugin" -B "$template" -G "$generator" "${launcher[@]}" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DQt6_DIR="$qt_dir" -DCMAKE_PREFIX_PATH="$root/usr" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/template.log" 2>&1 || { cat "$work/template.log"; fail "configure"; }
grep -qx "CrawlerLab_DIR:PATH=$root/usr/$libdir/cmake/CrawlerLab" "$template/CMakeCache.txt" ||
  fail "the template found CrawlerLab elsewhere: $(grep CrawlerLab_DIR "$template/CMakeCache.txt")"
cmake --build "$template" >>"$work/template.log" 2>&1 || { cat "$work/template.log"; fail "build the template"; }
CRAWLERLAB_PLUGIN_PATH=$template "$cli" plugins --json >"$work/template-plugins.json"
python3 - "$work/template-plugins.json" "$template/" <<'EOF'
import json, sys
plugins = json.load(open(sys.argv[1]))["plugins"]
if not any(p["id"] == "expected-sarsa" and p["status"] == "loaded" and p["file"].startswith(sys.argv[2])
           for p in plugins):
    sys.exit(f"the template's expected-sarsa is not loaded from {sys.argv[2]}: {plugins}")
EOF

step "6. appstreamcli, desktop-file-validate, lintian"
appstreamcli validate --no-net "$root/usr/share/metainfo/org.crawlerlab.CrawlerLab.metainfo.xml"
desktop-file-validate "$root/usr/share/applications/org.crawlerlab.CrawlerLab.desktop"
# --fail-on error: errors fail (packaging/debian/lintian-overrides says why each is not one). Only the checks that
# can report an error run: the tags of severity error that Debian's profile has (the team/ folders are other
# profiles'), so the warnings' checks cost nothing; docs/packaging.md lists the warnings a full run gives.
find /usr/share/lintian/tags -path '*/team/*' -prune -o -name '*.tag' -print |
  xargs grep -l '^Severity: error' | xargs sed -n 's/^Tag: //p' | sort -u >"$work/error-tags.txt"
[ "$(wc -l <"$work/error-tags.txt")" -gt 100 ] || fail "lintian's error tags not found: $(wc -l <"$work/error-tags.txt")"
status=0
lintian --fail-on error --no-cfg --tags-from-file "$work/error-tags.txt" "$deb" >"$work/lintian.log" 2>&1 || status=$?
grep -v "running with root privileges" "$work/lintian.log" || true
[ "$status" -eq 0 ] || fail "lintian reports errors ($status)"
step "done"
echo "package test: passed"
