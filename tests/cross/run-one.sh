#!/bin/sh
# One unit test of a cross build under qemu, logged as tests/run-one.sh logs
# it (so that tests/summary.sh reads it), named after the test, not the qemu.
# usage: run-one.sh LOG BINARY [QEMU ARGS...]   (no QEMU: run natively)
log=$1 bin=$2
shift 2
sh tests/run-one.sh cmocka "$log" "$@" "$bin"
name=$(basename "$bin")
sed "\$s|^@run-one name=[^ ]* |@run-one name=$name |" "$log" > "$log.named" && mv "$log.named" "$log"
