#!/usr/bin/env bash
# Opens a report.html in headless Chromium and checks that it renders: every
# image decoded (none broken), its tables present, every relative link pointing
# at an existing file. Optionally saves a screenshot of the page.
#   scripts/check_report.sh REPORT.html [SCREENSHOT.png]
# Exit 0 when the page is whole, 1 with the reason otherwise, 2 on bad usage.
set -euo pipefail
report=${1:?usage: check_report.sh REPORT.html [SCREENSHOT.png]}
shot=${2:-}
[ -s "$report" ] || { echo "check_report: $report is missing or empty"; exit 2; }
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "check_report: no chromium (Debian package chromium; scripts/setup.sh installs it)"; exit 2; }
dir=$(cd "$(dirname "$report")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# a copy beside the original (so that relative links resolve) with a probe that
# writes what it finds into the title once the page has loaded
probe="$dir/.check_report_$$.html"
trap 'rm -rf "$tmp" "$probe"' EXIT
sed 's|</body></html>|<script>window.addEventListener("load",()=>{const im=[...document.images];const bad=im.filter(i=>!i.complete\|\|i.naturalWidth===0).length;document.title="tcva-check images="+im.length+" broken="+bad+" tables="+document.querySelectorAll("table").length;});</script></body></html>|' \
  "$report" > "$probe"
flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run --user-data-dir="$tmp/profile"
       --virtual-time-budget=30000 --allow-file-access-from-files)
"$browser" "${flags[@]}" --dump-dom "file://$probe" > "$tmp/dom.html" 2> "$tmp/chromium.log" || {
  echo "check_report: chromium failed on $report"; tail -5 "$tmp/chromium.log"; exit 1; }
verdict=$(grep -o 'tcva-check images=[0-9]* broken=[0-9]* tables=[0-9]*' "$tmp/dom.html" || true)
[ -n "$verdict" ] || { echo "check_report: the page did not finish loading in chromium"; exit 1; }
read -r images broken tables <<< "$(echo "$verdict" | grep -o '=[0-9]*' | tr -d '=' | tr '\n' ' ')"
echo "check_report: $report: $images images, $broken broken, $tables tables"
[ "$images" -gt 0 ] || { echo "check_report: no images"; exit 1; }
[ "$broken" -eq 0 ] || { echo "check_report: $broken images do not render"; exit 1; }
[ "$tables" -gt 0 ] || { echo "check_report: no tables"; exit 1; }
# relative links must point at files that exist
while read -r href; do
  case "$href" in http*|data:*|\#*|mailto:*) continue ;; esac
  [ -e "$dir/$href" ] || { echo "check_report: broken link $href"; exit 1; }
done < <(grep -o 'href="[^"]*"' "$report" | sed 's/^href="//; s/"$//')
if [ -n "$shot" ]; then
  "$browser" "${flags[@]}" --hide-scrollbars --window-size=1200,2400 --screenshot="$shot" "file://$dir/$(basename "$report")" > /dev/null 2>&1
  [ -s "$shot" ] || { echo "check_report: no screenshot written"; exit 1; }
fi
