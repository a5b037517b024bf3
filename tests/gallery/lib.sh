# Sourced by the gallery tests: a scratch directory removed on exit, and
# pass/fail counting (ok, bad MESSAGE, finish).
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
finish() { echo "$pass passed, $fail failed"; [ $fail -eq 0 ]; }
