#!/usr/bin/env bash
# The annotator's window driven like a user, under a virtual display (Xvfb) with xdotool:
# draw a box with the mouse, choose its class by typing, link "new box rests on the apple",
# save with Ctrl+S, take a screenshot with p, nudge the selected box with Right (1 px) and
# Shift+Right (10 px), step images with Page Down / Page Up, jump with g (Tab completing the id),
# draw a second box that takes the sticky class without a prompt, quit with q; then check the XML
# written. On the way:
# a PNG in JPEGImages/ is not offered (the toolkit reads <id>.jpg only) and is named, and a second
# session on the dataset, while the window has it open, is refused (exit 2, the window's pid).
#
# Usage: annotate_gui_test.sh VMRD_EXE SAMPLE_ROOT OUTPUT_DIR
#   SAMPLE_ROOT (tests/data/sample) is copied to OUTPUT_DIR/data first and never written.
#   The screenshot is left in OUTPUT_DIR/annotator.png; with VMRD_UPDATE_SCREENSHOT=1 it is also
#   copied to docs/images/annotator.png (the picture in docs/annotator.md).
# Exit status: 0 passed, 1 failed (the reason is printed), 77 skipped (xvfb-run, Xvfb or xdotool
# missing; scripts/packages.txt lists them, so CI has them).
set -u

if [ $# -ne 3 ]; then
  echo "usage: $0 VMRD_EXE SAMPLE_ROOT OUTPUT_DIR" >&2
  exit 2
fi
VMRD=$1
SAMPLE=$2
OUT=$3
HERE=$(cd "$(dirname "$0")" && pwd)

for tool in xvfb-run Xvfb xdotool python3; do
  if ! command -v "$tool" > /dev/null 2>&1; then
    echo "SKIP: $tool is not installed (Debian: apt-get install xvfb xdotool python3)"
    exit 77
  fi
done

# Run the rest on a display of our own: a free number (-a), large enough for the window.
if [ -z "${VMRD_GUI_TEST_DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1600x1200x24 -nolisten tcp" \
    env VMRD_GUI_TEST_DISPLAY=1 bash "$0" "$@"
fi

APP=""
LOG="$OUT/annotate.log"
fail() {
  echo "FAIL: $*" >&2
  if [ -n "$APP" ] && kill -0 "$APP" 2> /dev/null; then
    echo "  window title: $(xdotool getwindowname "$WIN" 2> /dev/null)" >&2
  fi
  if [ -f "$LOG" ]; then
    echo "  --- the annotator's output ($LOG) ---" >&2
    sed 's/^/  /' "$LOG" >&2
  fi
  exit 1
}
cleanup() {
  if [ -n "$APP" ] && kill -0 "$APP" 2> /dev/null; then kill "$APP" 2> /dev/null; fi
}
trap cleanup EXIT

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.1 s until it succeeds.
wait_for() {
  local seconds=$1 what=$2
  shift 2
  local tries=$((seconds * 10))
  while ! "$@" > /dev/null 2>&1; do
    tries=$((tries - 1))
    if [ "$tries" -le 0 ]; then fail "waited ${seconds} s for $what"; fi
    if [ -n "$APP" ] && ! kill -0 "$APP" 2> /dev/null; then
      fail "the annotator exited while waiting for $what"
    fi
    sleep 0.1
  done
}
title_matches() { xdotool getwindowname "$WIN" | grep -Eq -- "$1"; }
file_has() { grep -q -- "$2" "$1"; }

rm -rf "$OUT"
mkdir -p "$OUT"
cp -R "$SAMPLE" "$OUT/data" || fail "cannot copy $SAMPLE"
chmod -R u+w "$OUT/data"
XML="$OUT/data/Annotations/00001.xml"
# Not an image of the dataset: the window offers 8 images, not 9, and says what it skipped.
cp "$OUT/data/JPEGImages/00001.jpg" "$OUT/data/JPEGImages/00009.png"

"$VMRD" annotate "$OUT/data" > "$LOG" 2>&1 &
APP=$!

WIN=$(timeout 30 xdotool search --sync --onlyvisible --name '^vmrd annotate' | head -n 1)
[ -n "$WIN" ] || fail "no window named 'vmrd annotate' appeared within 30 s"
wait_for 20 "the first image (title '00001 (1/8)')" title_matches ' - 00001 \(1/8\)$'
grep -qF "vmrd annotate: 1 image skipped: only JPEGImages/<id>.jpg are read (00009.png)" "$LOG" ||
  fail "the skipped PNG is not named in $LOG"

# A second session while the window holds the dataset: refused, naming the window's pid.
printf 'open 00002\nmove 1 1 1\nsave\n' > "$OUT/second.txt"
SECOND=$("$VMRD" annotate "$OUT/data" --script "$OUT/second.txt" 2>&1)
SECOND_STATUS=$?
[ "$SECOND_STATUS" -eq 2 ] || fail "a second session exited with $SECOND_STATUS, not 2: $SECOND"
[ "$SECOND" = "$OUT/data: another vmrd annotate session (pid $APP) has this dataset open" ] ||
  fail "a second session said: $SECOND"
cmp -s "$SAMPLE/Annotations/00002.xml" "$OUT/data/Annotations/00002.xml" ||
  fail "the refused session changed Annotations/00002.xml"
# No window manager here: give the window the keyboard and put the pointer on it.
xdotool windowfocus --sync "$WIN" 2> /dev/null || true
xdotool mousemove --window "$WIN" 600 40

# The image (640x480) sits at the window's origin, at scale 1: window pixel (x, y) is image
# pixel (x + 1, y + 1). Draw from (20, 360) to (100, 440): the box 21 361 101 441.
xdotool key w
xdotool mousemove --window "$WIN" 20 360 mousedown 1
xdotool mousemove --window "$WIN" 50 390 mousemove --window "$WIN" 80 420
xdotool mousemove --window "$WIN" 100 440 mouseup 1
# Its class: typing filters the class list ("cup" leaves only cup); Enter accepts.
xdotool type --delay 40 cup
xdotool key Return
wait_for 10 "the new box (title ending in ' *', unsaved)" title_matches ' \*$'

# "The new box rests on the apple" (index 2, box 440 200 530 290): r, click A, click B.
xdotool key r
xdotool mousemove --window "$WIN" 60 400 click 1
xdotool mousemove --window "$WIN" 485 270 click 1

xdotool key ctrl+s
wait_for 10 "Ctrl+S to write $XML" file_has "$XML" '<name>cup</name>'
wait_for 10 "the title to lose its unsaved marker" title_matches ' - 00001 \(1/8\)$'

# Select the new box (a click near its centre means the box, not the arrow that starts there),
# so that the screenshot shows its handles; the screenshot key writes the canvas
# (ROOT/vmrd-annotate-<id>.png); then quit.
xdotool mousemove --window "$WIN" 62 402 click 1
xdotool key p
SHOT="$OUT/data/vmrd-annotate-00001.png"
wait_for 10 "the screenshot $SHOT" test -s "$SHOT"

# Nudge the selected box: Right moves it 1 px, Shift+Right 10 px (Session::move, saved).
xdotool key Right
xdotool key ctrl+s
wait_for 10 "Right to move 4 by 1 px (xmin 22 saved)" file_has "$XML" '<xmin>22</xmin>'
xdotool key shift+Right
xdotool key ctrl+s
wait_for 10 "Shift+Right to move 4 by 10 px (xmin 32 saved)" file_has "$XML" '<xmin>32</xmin>'

# Page Down / Page Up step images (Esc first: with no box selected).
xdotool key Escape Next
wait_for 10 "Page Down to show 00002" title_matches ' - 00002 \(2/8\)$'
xdotool key Prior
wait_for 10 "Page Up to show 00001" title_matches ' - 00001 \(1/8\)$'

# g: "0000" and Tab completes to 00001; Backspace, 5, Enter goes to 00005.
xdotool key g
xdotool type --delay 40 0000
xdotool key Tab BackSpace 5 Return
wait_for 10 "g to go to 00005" title_matches ' - 00005 \(5/8\)$'

# A second box takes the last class used (cup) without the class prompt.
XML5="$OUT/data/Annotations/00005.xml"
xdotool key w
xdotool mousemove --window "$WIN" 20 20 mousedown 1
xdotool mousemove --window "$WIN" 40 40 mousemove --window "$WIN" 60 60 mouseup 1
wait_for 10 "the sticky class's box (title ending in ' *')" title_matches ' \*$'
xdotool key ctrl+s
wait_for 10 "Ctrl+S to write the sticky box to $XML5" file_has "$XML5" '<xmin>21</xmin>'
grep -B8 '<xmin>21</xmin>' "$XML5" | grep -q '<name>cup</name>' ||
  fail "the second box is not a cup: $(cat "$XML5")"
xdotool key q
for _ in $(seq 100); do
  kill -0 "$APP" 2> /dev/null || break
  sleep 0.1
done
if kill -0 "$APP" 2> /dev/null; then fail "q did not close the window (nothing was unsaved)"; fi
wait "$APP"
STATUS=$?
APP=""
[ "$STATUS" -eq 0 ] || fail "vmrd annotate exited with status $STATUS"

# The XML: the new object with its class and box, and the relation on both sides.
python3 - "$XML" << 'EOF' || fail "the XML written is not as expected (above)"
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
objects = {}
for o in root.findall("object"):
    b = o.find("bndbox")
    objects[int(o.findtext("index"))] = {
        "name": o.findtext("name"),
        "box": tuple(float(b.findtext(k)) for k in ("xmin", "ymin", "xmax", "ymax")),
        "father": [int(n.text) for n in o.find("father").findall("num")],
        "children": [int(n.text) for n in o.find("children").findall("num")],
    }
problems = []
def expect(what, got, want):
    if got != want:
        problems.append(f"{what}: {got!r}, expected {want!r}")
expect("indices", sorted(objects), [1, 2, 3, 4])
new = objects.get(4, {})
expect("object 4's class", new.get("name"), "cup")
expect("object 4's box", new.get("box"), (32.0, 361.0, 112.0, 441.0))  # nudged by 1 + 10
expect("object 4's <father>", new.get("father"), [2])
expect("object 4's <children>", new.get("children"), [])
expect("object 2's <children>", objects.get(2, {}).get("children"), [4])
expect("object 2's <father>", objects.get(2, {}).get("father"), [])
# What was there stays: the pen (3) on the notebook (1).
expect("object 3's <father>", objects.get(3, {}).get("father"), [1])
expect("object 1's <children>", objects.get(1, {}).get("children"), [3])
for p in problems:
    print("  " + p, file=sys.stderr)
sys.exit(1 if problems else 0)
EOF

cp "$SHOT" "$OUT/annotator.png"
if [ "${VMRD_UPDATE_SCREENSHOT:-0}" = 1 ]; then
  mkdir -p "$HERE/../../docs/images"
  cp "$SHOT" "$HERE/../../docs/images/annotator.png"
  echo "updated docs/images/annotator.png"
fi
echo "PASS: drew 4 cup (21 361 101 441) resting on 2 apple, saved with Ctrl+S, nudged it by 1 and"
echo "  10 px, stepped with Page Down/Up, jumped with g, drew a sticky-class cup, quit with q"
