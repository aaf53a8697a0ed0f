#!/usr/bin/env bash
# scripts/viewer_install.sh against a stand-in npm (on PATH, logging its calls): it installs when
# node_modules is missing or package-lock.json changed, never otherwise (offline set-up), and an
# npm that cannot reach its registry ends in one message and exit status 0, nothing installed.
set -euo pipefail
script="$(cd "$(dirname "$0")/../.." && pwd)/scripts/viewer_install.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin" "$work/viewer"
echo '{"lockfileVersion": 3}' > "$work/viewer/package-lock.json"
# The stand-in: logs "ci", then fails while $work/offline exists, else makes node_modules.
cat > "$work/bin/npm" <<STANDIN
#!/usr/bin/env bash
echo ci >> "$work/npm.log"
[ -e "$work/offline" ] && { echo "npm error network ENOTFOUND" >&2; exit 1; }
mkdir -p node_modules/three
STANDIN
chmod +x "$work/bin/npm"
export PATH="$work/bin:$PATH"
fail() { echo "FAIL: $*" >&2; exit 1; }
calls() { wc -l < "$work/npm.log" 2>/dev/null || echo 0; }

touch "$work/offline"
bash "$script" "$work/viewer" 2> "$work/err" || fail "an unreachable registry is not an error"
grep -q "npm could not install" "$work/err" || fail "no message when npm fails: $(cat "$work/err")"
[ "$(grep -c . "$work/err")" -eq 1 ] || fail "more than one line of message: $(cat "$work/err")"
! bash "$script" --installed "$work/viewer" || fail "a failed install counts as installed"

rm "$work/offline"
bash "$script" "$work/viewer" || fail "install failed"
bash "$script" --installed "$work/viewer" || fail "an install does not count as installed"
[ "$(calls)" -eq 2 ] || fail "expected 2 npm calls, got $(calls)"

touch "$work/offline"
bash "$script" "$work/viewer" 2> "$work/err" || fail "offline with packages present failed"
[ "$(calls)" -eq 2 ] || fail "npm called although nothing changed"
[ ! -s "$work/err" ] || fail "a message although nothing was needed: $(cat "$work/err")"

rm "$work/offline"
echo '{"lockfileVersion": 3, "changed": true}' > "$work/viewer/package-lock.json"
! bash "$script" --installed "$work/viewer" || fail "a changed lock file counts as installed"
bash "$script" "$work/viewer" || fail "reinstall failed"
[ "$(calls)" -eq 3 ] || fail "a changed package-lock.json did not reinstall"
echo "ok"
