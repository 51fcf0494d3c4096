# suite_display.sh - sourced by run_all.sh: towview in a real browser
# (chromium, Selenium) and its HTTP side against bad clients.
if [ -z "${SKIP_DISPLAY:-}" ]; then
    mkdir -p "$B/shots"
    check towview-browser /usr/bin/python3 tests/host/test_towview.py "$B" "$B/shots"
    check towview-http-bad-clients /usr/bin/python3 tests/host/test_towview_http.py "$B"
fi
