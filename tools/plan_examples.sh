#!/bin/sh
# The towplan examples under docs/ (docs/planning.md), made into DIR:
# `make plan-examples` writes them to docs/, tests/host/test_plan.sh to a scratch
# directory and compares byte for byte (the card's date is fixed, and
# towplan stamps the PDF with it).
B=${1:-build}; D=${2:-docs}
set -e
P=$B/bin/towplan
# the example body over the example sortie, in SI units
"$P" --config examples/sortie.ini --altitude-m 0,1500,3000 --tas 20:75:5 --sortie examples/sortie.scn \
    --plot "$D/towplan-sortie.png" -o /dev/null 2>/dev/null
# the body whose exact and lateral limits bind, with no safe payout below 60 m/s
"$P" --config examples/lateral.ini --altitude-m 0,1500,3000 --tas 20:150:5 \
    --plot "$D/towplan-lateral.png" -o /dev/null 2>/dev/null
# the crew's card for the example body, aviation units, and its picture
"$P" --config examples/sortie.ini --altitude-ft 0,5000,10000 --tas 20:75:5 --units aviation \
    --date 2026-12-15 --card "$D/towplan-card.pdf" -o /dev/null 2>/dev/null
pdftoppm -r 110 -png -singlefile "$D/towplan-card.pdf" "$D/towplan-card"
# a body whose band ends far below its drum (the light-wire limit, 321 m, on a 2,000 m drum): the
# length axis follows the band; its chart in SI, its card in aviation units
"$P" --config examples/longdrum.ini --altitude-m 0,1500,3000 --tas 20:75:5 \
    --plot "$D/towplan-longdrum.png" -o /dev/null 2>/dev/null
"$P" --config examples/longdrum.ini --altitude-ft 0,5000,10000 --tas 20:75:5 --units aviation \
    --date 2026-12-15 --card "$D/towplan-longdrum-card.pdf" -o /dev/null 2>/dev/null
pdftoppm -r 110 -png -singlefile "$D/towplan-longdrum-card.pdf" "$D/towplan-longdrum-card"
# the lateral body with the lumped-mass model's limits beside the paper's (beyond the paper)
"$P" --config examples/lateral.ini --altitude-m 0 --tas 20:150:5 --lumped \
    --plot "$D/towplan-lumped.png" -o /dev/null 2>/dev/null
