#!/bin/sh
# make bench: benchmarks (never run by make test).
set -e
echo "bench: nothing to measure yet"
