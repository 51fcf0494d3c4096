#!/bin/sh
# record.sh NAME FILE - the benchmark targets' results into
# docs/measurements.md: FILE's text replaces the block between the lines
# "<!-- NAME: begin -->" and "<!-- NAME: end -->", headed by the date, the
# machine and the commit it was measured on. The page's other text is kept.
set -e
name=$1; file=$2; doc=docs/measurements.md
grep -q "^<!-- $name: begin -->$" "$doc" || { echo "record.sh: no '$name' block in $doc"; exit 1; }
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git status --porcelain 2>/dev/null | grep -v '^??' | grep -qv ' docs/measurements.md$' && echo " + uncommitted changes" || true)
tmp=$(mktemp)
{
    echo "Measured $(date -u '+%Y-%m-%d %H:%M UTC') on $(uname -sm) $(uname -r), ${cpu:-unknown CPU}, $(nproc) cores; commit $rev$dirty:"
    echo
    echo '```'
    cat "$file"
    echo '```'
} > "$tmp"
awk -v name="$name" -v body="$tmp" '
    $0 == "<!-- " name ": begin -->" { print; while ((getline l < body) > 0) print l; skip = 1; next }
    $0 == "<!-- " name ": end -->" { skip = 0 }
    !skip { print }' "$doc" > "$doc.new"
mv "$doc.new" "$doc"
rm -f "$tmp"
echo "recorded in $doc ($name)"
