#!/bin/sh
# expect_error.sh REGEX CMD...: CMD must exit with status 2 (a user error), print exactly one
# "stemcut: error:" line, and that line must match REGEX.
re="$1"; shift
out=$("$@" 2>&1); rc=$?
echo "$out"
[ "$rc" -eq 2 ] || { echo "expected exit status 2, got $rc"; exit 1; }
n=$(echo "$out" | grep -c "stemcut: error:")
[ "$n" -eq 1 ] || { echo "expected one error line, got $n"; exit 1; }
echo "$out" | grep -E -q "$re" || { echo "error message does not match: $re"; exit 1; }
