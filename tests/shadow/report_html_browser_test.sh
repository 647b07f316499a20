#!/bin/sh
# report.html in Debian's headless Chromium: the pages that atm_shadow_tests writes (a hand-made
# recording's, an empty one's) run their script with no console message (an uncaught error, a
# resource the page's Content-Security-Policy refused), set the rendered marker, fill the alert
# table, and give a screenshot with more on it than a blank page's; every alert's views draw, as
# a click on its row would draw them. Without Chromium the test fails: deploy/install-deps.sh
# installs it.
# Arguments: the atm_shadow_tests binary.
set -u
tests_binary="$1"
if ! command -v chromium > /dev/null 2>&1; then
  echo "FAIL chromium is not installed: deploy/install-deps.sh installs it"
  exit 1
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
if ! ATC_REPORT_HTML_DIR="$dir" "$tests_binary" \
    --gtest_filter=ReportHtmlOfARecording.WritesThePagesForTheBrowserTest > "$dir/pages.out" 2>&1
then
  cat "$dir/pages.out"
  echo "FAIL the pages were not written"
  exit 1
fi

# Chromium on its own profile, with nothing of its own to fetch; every console message on stderr.
browse() {
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d "$dir/profile.XXXXXX")" --enable-logging=stderr --v=0 "$@"
}

# The sample page drawing each alert in turn before it sets the marker.
sed 's|document.body.dataset.rendered = "ok";|report.alerts.forEach((_, i) => showAlert(i)); &|' \
  "$dir/sample.html" > "$dir/every-alert.html"
grep -q 'showAlert(i)); document.body' "$dir/every-alert.html" ||
  fail "every-alert: the page's marker line was not found"

# The screenshot of an empty page, which a drawn page's must outweigh.
printf '<!DOCTYPE html><html><head><meta charset="utf-8"></head><body></body></html>\n' \
  > "$dir/blank.html"
browse --screenshot="$dir/blank.png" --window-size=1400,3000 "file://$dir/blank.html" \
  > /dev/null 2>&1 || fail "blank: --screenshot exited $?"
blank_size=$(wc -c < "$dir/blank.png" 2> /dev/null || echo 0)

for page in sample empty every-alert; do
  html="$dir/$page.html"
  browse --dump-dom "file://$html" > "$dir/$page.dom" 2> "$dir/$page.dom.err" ||
    fail "$page: --dump-dom exited $?: $(tail -3 "$dir/$page.dom.err")"
  grep -q 'data-rendered="ok"' "$dir/$page.dom" ||
    fail "$page: the script did not set the rendered marker"
  browse --screenshot="$dir/$page.png" --window-size=1400,3000 "file://$html" \
    > "$dir/$page.out" 2> "$dir/$page.err" ||
    fail "$page: --screenshot exited $?: $(tail -3 "$dir/$page.err")"
  # Chromium logs each console message (an uncaught error, a refused resource) as a CONSOLE line.
  if grep CONSOLE "$dir/$page.dom.err" "$dir/$page.err"; then
    fail "$page: console messages (above)"
  fi
  size=$(wc -c < "$dir/$page.png" 2> /dev/null || echo 0)
  [ "$size" -gt $((blank_size + 10000)) ] ||
    fail "$page: a screenshot of $size bytes, a blank page's $blank_size"
done
grep -q 'id="alert-row-1"' "$dir/sample.dom" || fail "sample: the alert table has no second row"
grep -q '<dt>First advice</dt>' "$dir/sample.dom" || fail "sample: the first alert is not shown"
grep -q '<td colspan="9">no data</td>' "$dir/empty.dom" || fail "empty: the alert table's no data"

[ "$failures" -eq 0 ] || exit 1
echo "ok: report.html drawn in Chromium (screenshots of $(wc -c < "$dir/sample.png") and" \
  "$(wc -c < "$dir/empty.png") bytes, a blank page's $blank_size)"
