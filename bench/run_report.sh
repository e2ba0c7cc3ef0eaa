#!/bin/sh
# bench/run_report.sh B ARGS... - run bench/report.py ARGS with the
# Python of the build's own virtual environment, $B/venv, which
# scripts/deps.sh bench creates and fills (numpy, scipy, matplotlib) when
# something is missing, saying what it did.  PYTHON=... runs report.py
# with that interpreter instead (no venv).
set -u
B=$1
shift
here=$(dirname "$0")
if [ -n "${PYTHON:-}" ]; then
    exec "$PYTHON" "$here/report.py" "$@"
fi
B="$B" sh "$here/../scripts/deps.sh" bench >&2 || exit 1
exec "$B/venv/bin/python" "$here/report.py" "$@"
