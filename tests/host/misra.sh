#!/bin/sh
# MISRA C:2012 over firmware/ with cppcheck's misra addon (Debian's
# cppcheck 2.10). The deviations are listed per rule, with their reasons,
# in docs/misra.md; docs/misra-deviations.txt holds the count per (rule,
# file) that those reasons cover. Any other count, a new violation or one
# fixed, fails: a new deviation needs its reason written first.
#   sh tests/host/misra.sh            check (make lint)
#   sh tests/host/misra.sh --update   rewrite docs/misra-deviations.txt after a
#                                reviewed change (then explain it in docs/misra.md)
set -e
LIST=docs/misra-deviations.txt
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cppcheck --addon=misra --std=c99 -DTOW_ASSERT_HOOK -Ifirmware --suppress=missingIncludeSystem -q \
    --template='{file} {id}' firmware/*.c 2> "$t/raw"
if grep -v " misra-c2012-" "$t/raw" | grep -q .; then
    echo "cppcheck reported something other than MISRA findings:"; grep -v " misra-c2012-" "$t/raw"; exit 1
fi
sed 's/ misra-c2012-/ /' "$t/raw" | awk '{print $2, $1}' | sort | uniq -c |
    awk '{print $2, $3, $1}' | sort -t' ' -k1,1V -k2,2 > "$t/now"
if [ "${1:-}" = --update ]; then
    { echo "# MISRA C:2012 findings of cppcheck 2.10's misra addon over firmware/*.c, per rule and"
      echo "# file: RULE FILE COUNT. Written by 'sh tests/host/misra.sh --update'; checked by make lint."
      echo "# Each rule's deviation and its reason: docs/misra.md."
      cat "$t/now"; } > "$LIST"
    echo "misra: $(awk '{s += $3} END {print s}' "$t/now") findings written to $LIST"
    exit 0
fi
grep -v '^#' "$LIST" > "$t/want"
if ! cmp -s "$t/want" "$t/now"; then
    echo "MISRA findings differ from $LIST (< listed, > now):"
    diff "$t/want" "$t/now" || true
    echo "a new finding: fix it, or add its deviation and reason to docs/misra.md and run 'sh tests/host/misra.sh --update'"
    exit 1
fi
echo "misra: $(awk '{s += $3} END {print s}' "$t/now") findings over $(cut -d' ' -f1 "$t/now" | sort -u | wc -l) rules, all deviations listed with their reasons (docs/misra.md)"
