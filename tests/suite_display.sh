# suite_display.sh - sourced by run_all.sh: towview in a real browser
# (chromium, Selenium) and its HTTP side against bad clients.
# (the screenshots, about 35 s of a live page, are make screenshots' alone: nothing here judges them)
if [ -z "${SKIP_DISPLAY:-}" ]; then
    check towview-browser /usr/bin/python3 tests/host/test_towview.py "$B"
    check towview-http-bad-clients /usr/bin/python3 tests/host/test_towview_http.py "$B"
fi
