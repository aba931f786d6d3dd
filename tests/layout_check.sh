#!/usr/bin/env bash
# The layout check (scripts/check-layout) on the tree, and on a fixture with
# one upward include, one forbidden outside library and one unlisted library
# folder: the tree must pass and the fixture must fail with exactly those
# three lines, so the check cannot silently stop checking.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
check="$root/scripts/check-layout"
"$check"
t="$(mktemp -d)"
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/sim" "$t/nsga2" "$t/oddlib"
echo '#include "micro/micro_problem.hpp"' >"$t/sim/a.cpp"
printf '#include <vector>\n#include <unistd.h>\n#include <yaml-cpp/yaml.h>\n' >"$t/nsga2/b.hpp"
touch "$t/oddlib/CMakeLists.txt"
set +e
out="$("$check" --root "$t")"
rc=$?
set -e
[[ $rc == 1 ]] || { echo "fixture: exit $rc, expected 1"; exit 1; }
expected="sim/a.cpp:1: sim/ includes micro/micro_problem.hpp: against the layout (sim/ may include base)
nsga2/b.hpp:3: nsga2/ includes <yaml-cpp/yaml.h>, an outside library it may not use
oddlib/: a library folder missing from scripts/check-layout's table"
[[ "$out" == "$expected" ]] || { printf 'fixture: got\n%s\nexpected\n%s\n' "$out" "$expected"; exit 1; }
echo "layout check: the tree passes and the fixture's three faults are found"
