#!/bin/sh
# vm_files.sh CONSOLE DIR - the files a test VM sent back over its console
# (between "@@FILE name" and "@@END" lines, CRs dropped) into DIR.
awk -v dir="$2" '
    { sub(/\r$/, "") }
    /^@@FILE / { f = dir "/" $2; printf "" > f; next }
    /^@@END/ { close(f); f = ""; next }
    f != "" { print >> f }' "$1"
