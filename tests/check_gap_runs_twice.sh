#!/bin/sh
# stemcut gap FILE on the study's measured data, twice into the same folder: the second
# invocation finds every simulation in the cache (ctest's regular expressions check what it prints).
set -eu
exe="$1"; file="$2"; out="$3"
rm -rf "$out"
"$exe" gap "$file" --measured scenarios/measured/cao2024 --out "$out" --cache "$out/cache"
"$exe" gap "$file" --measured scenarios/measured/cao2024 --out "$out" --cache "$out/cache"
