#!/usr/bin/env bash
# Installs viewer/'s npm packages (three.js for the report's 3D replay, playwright-core for its
# browser test) only when they are missing or viewer/package-lock.json changed since the last
# install: a stamp in node_modules holds the lock file's checksum, so that set-up runs offline once
# the packages are there. Without the npm registry on a first install nothing fails: the C++ build,
# the tests and the report work, and only the 3D replay and its test are skipped (one message).
#   scripts/viewer_install.sh [VIEWER_DIR]            install if needed (scripts/setup.sh)
#   scripts/viewer_install.sh --installed [VIEWER_DIR] exit status 0 when installed (scripts/test.sh)
set -euo pipefail
check_only=false
if [ "${1:-}" = "--installed" ]; then check_only=true; shift; fi
viewer="$(cd "${1:-$(dirname "$0")/../viewer}" && pwd)"
stamp="$viewer/node_modules/.evovox-package-lock.sha256"
lock_sum="$(sha256sum "$viewer/package-lock.json" | cut -d' ' -f1)"
installed() { [ "$(cat "$stamp" 2>/dev/null)" = "$lock_sum" ]; }
if $check_only; then installed; exit; fi
installed && exit 0
# A short timeout: an unreachable registry costs seconds, not npm's default minutes.
if npm_output="$(cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error --fetch-retries=1 \
                   --fetch-timeout=20000 2>&1)"; then
  echo "$lock_sum" > "$stamp"
else
  echo "scripts/setup.sh: npm could not install $viewer's packages (npm: $(head -n 1 <<< "$npm_output"));" \
       "everything else works, but reports have no 3D replay and scripts/test.sh skips the viewer's" \
       "test until scripts/setup.sh is run again with the registry reachable" >&2
fi
