#!/usr/bin/env bash
# Debian's Chromium for the browser tests (report and annotation pages), driven by Playwright.
# Playwright's own browser download cannot work here; the tests launch /usr/bin/chromium instead.
set -euo pipefail
if [ -x /usr/bin/chromium ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install_browser.sh: need root to apt-get install chromium" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends chromium fonts-dejavu-core >/dev/null
