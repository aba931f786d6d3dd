#!/usr/bin/env bash
# scripts/check-bits tells a binary from itself and from one whose output
# differs by one byte: "identical" and exit 0, then "DIFFERS" and exit 1.
#   tests/check_bits_test.sh MICRO3D_BINARY
set -euo pipefail
micro3d="$1"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The same program, but every CSV it writes gets one more byte.
cat >"$work/perturbed" <<SCRIPT
#!/usr/bin/env bash
set -euo pipefail
"$micro3d" "\$@"
prev=""
for a in "\$@"; do [[ "\$prev" == --csv ]] && printf ' ' >>"\$a"; prev="\$a"; done
SCRIPT
chmod +x "$work/perturbed"

out=$("$root/scripts/check-bits" --before "$micro3d" --after "$micro3d" --count 1) || {
  echo "check-bits failed on one binary against itself:"; echo "$out"; exit 1; }
grep -q '^check-bits: identical$' <<<"$out" || { echo "no 'identical' line:"; echo "$out"; exit 1; }

set +e
out=$("$root/scripts/check-bits" --before "$micro3d" --after "$work/perturbed" --count 1)
code=$?
set -e
[[ $code -eq 1 ]] || { echo "exit $code, not 1, for differing outputs:"; echo "$out"; exit 1; }
[[ $(grep -c 'DIFFERS' <<<"$out") -eq 15 ]] || { echo "not every job differs:"; echo "$out"; exit 1; }

set +e
"$root/scripts/check-bits" --before "$work/missing" >/dev/null 2>&1
code=$?
set -e
[[ $code -eq 2 ]] || { echo "exit $code, not 2, for a missing binary"; exit 1; }
echo "check-bits: tells identical from differing outputs"
