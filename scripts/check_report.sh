#!/usr/bin/env bash
# Renders a calibration report in headless Chromium and fails on a broken layout:
#   scripts/check_report.sh [--install] [--max-height PX] REPORT.html
#   scripts/check_report.sh [--install] --sample REPOSE_EXE
# The second form first makes a small calibration (tests/data/report/calibrate.json: 15 tiny
# rendered runs, the bundled photos as the target, about a minute on 2 cores) and checks its report.
# A broken layout is: the page wider than the 1300-px window, a picture wider than its box, a
# gallery that does not show two pictures side by side, or a page taller than --max-height
# (default 25000 px; the report of 100 thumbnails in one column was 29,749). Prints the page's measurements. Exit 0: the layout holds; 1: it does not;
# 77: Chromium is not installed (without --install; scripts/install-deps.sh --browser installs it).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
install=0 max_height=25000 sample="" report=""
while [ $# -gt 0 ]; do
  case "$1" in
    --install) install=1 ;;
    --max-height) max_height=$2; shift ;;
    --sample) sample=$2; shift ;;
    -*) echo "check_report: error: unknown option $1" >&2; exit 2 ;;
    *) report=$1 ;;
  esac
  shift
done
if [ -z "$sample" ] && [ -z "$report" ]; then
  echo "check_report: error: give REPORT.html or --sample REPOSE_EXE" >&2
  exit 2
fi

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ] && [ "$install" -eq 1 ]; then
  "$root/scripts/install-deps.sh" --browser
  browser=$(command -v chromium || true)
fi
if [ -z "$browser" ]; then
  echo "check_report: skipped: Chromium is not installed (scripts/install-deps.sh --browser, or --install)"
  exit 77
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/repose-check-report.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
if [ -n "$sample" ]; then
  mkdir -p "$scratch/photos"
  cp "$root/tests/data/report/calibrate.json" "$scratch/"
  cp "$root/samples/photos/sh361-like-clean.png" "$root/samples/photos/sh363-like-plate.jpg" "$scratch/photos/"
  if ! "$sample" calibrate "$scratch/calibrate.json" --workdir "$scratch/work" >"$scratch/calibrate.log" 2>&1; then
    echo "check_report: the sample calibration failed:" >&2
    tail -5 "$scratch/calibrate.log" >&2
    exit 1
  fi
  report=$scratch/work/report.html
fi
[ -f "$report" ] || { echo "check_report: error: $report: no such file" >&2; exit 2; }

# The page measures itself once laid out and writes what it found into the DOM, which
# --dump-dom prints: a copy of the report with a script at its end (the report has none).
probe=$scratch/probe.html
python3 - "$report" "$probe" <<'PY'
import sys
html = open(sys.argv[1], encoding="utf-8").read()
script = """<script>
window.addEventListener('load', () => {
  const doc = document.documentElement, out = {height: doc.scrollHeight, width: doc.scrollWidth,
    window: window.innerWidth, wide: [], galleries: []};
  for (const img of document.images) {
    const box = img.parentElement.getBoundingClientRect(), r = img.getBoundingClientRect();
    if (r.width > box.width + 1 || r.right > window.innerWidth + 1) out.wide.push(img.alt.slice(0, 60));
  }
  // A gallery: a div.gallery's figures, or (reports before the grid) the figure.thumb of one parent.
  const groups = [...document.querySelectorAll('div.gallery')].map(g => [...g.querySelectorAll('figure')]);
  const thumbs = new Map();
  for (const f of document.querySelectorAll('figure.thumb'))
    thumbs.set(f.parentElement, [...(thumbs.get(f.parentElement) || []), f]);
  for (const figures of [...groups, ...thumbs.values()]) {
    const tops = figures.map(f => Math.round(f.getBoundingClientRect().top));
    out.galleries.push({figures: tops.length, rows: new Set(tops).size});
  }
  const p = document.createElement('pre'); p.id = 'layout'; p.textContent = JSON.stringify(out);
  document.body.appendChild(p);
});
</script>"""
open(sys.argv[2], "w", encoding="utf-8").write(html.replace("</body>", script + "</body>"))
PY
"$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1300,900 \
  --virtual-time-budget=10000 --dump-dom "file://$(realpath "$probe")" >"$scratch/dom.html" 2>"$scratch/chromium.log" || true
python3 - "$max_height" "$report" "$scratch/dom.html" <<'PY'
import html, json, re, sys
m = re.search(r'<pre id="layout">(.*?)</pre>', open(sys.argv[3], encoding="utf-8", errors="replace").read())
if not m:
    print("check_report: FAIL: the page did not lay out (no measurements from Chromium)")
    sys.exit(1)
d = json.loads(html.unescape(m.group(1)))
max_height, report = int(sys.argv[1]), sys.argv[2]
problems = []
if d["width"] > d["window"] + 1:
    problems.append(f"the page is {d['width']} px wide in a {d['window']}-px window")
for alt in d["wide"]:
    problems.append(f"a picture is wider than its box: {alt}")
for i, g in enumerate(d["galleries"]):
    want = (g["figures"] + 1) // 2
    if g["figures"] > 1 and g["rows"] != want:
        problems.append(f"gallery {i + 1}: {g['figures']} pictures in {g['rows']} rows, not {want} (two columns)")
if d["height"] > max_height:
    problems.append(f"the page is {d['height']} px tall, more than {max_height}")
galleries = ", ".join(f"{g['figures']} pictures in {g['rows']} rows" for g in d["galleries"]) or "none"
print(f"check_report: {report}: {d['height']} px tall, {d['width']} px wide in {d['window']}; galleries: {galleries}")
for p in problems:
    print(f"check_report: FAIL: {p}")
sys.exit(1 if problems else 0)
PY
