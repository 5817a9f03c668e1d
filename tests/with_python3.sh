#!/bin/sh
# Runs a Python test script with python3, or says it is skipped (exit 77,
# counted skipped by ctest) where python3 is not installed: a minimal
# Debian has none.
command -v python3 >/dev/null 2>&1 || { echo "SKIPPED: python3 is not installed (Debian: python3)"; exit 77; }
exec python3 "$@"
