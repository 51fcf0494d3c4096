# suite_host.sh - sourced by run_all.sh: the host programs' checks.
check example-log-regenerates sh tests/host/test_example_log.sh "$B"
check replay-candump-equals-csv sh tests/host/test_replay_equiv.sh "$B"
check replay-bad-lines sh tests/host/test_replay_errors.sh "$B"
check ini-errors sh tests/host/test_ini_errors.sh "$B"
check config-keys-doc-current python3 tools/mkconfig_doc.py --check firmware/tow_config.h docs/configuration.md
check integrate-confirms-limit sh tests/host/test_integrate.sh "$B"
# both cores: the two commands at once, failed when either fails
both() { sh -c "$1" & _p=$!; _r=0; sh -c "$2" || _r=1; wait $_p || _r=1; return $_r; }
# SKIP_SLOW (make check): the slowest host checks
[ -n "${SKIP_SLOW:-}" ] || check lumped-model-reproduces-39 sh tests/host/test_lumped.sh "$B"
check plot-written sh tests/host/test_plot.sh "$B"
check dbc-generated-canmatrix-decodes sh tests/host/test_dbc.sh "$B"
check replay-progress-bar sh tests/host/test_progress.sh "$B"
check cli-help-version-exit-codes sh tests/host/test_cli.sh "$B"
check interface-doc-is-the-programs sh tests/host/test_interface.sh "$B"
check assert-hook sh tests/host/test_assert.sh "$B"
check tension-monitor sh tests/host/test_monitor.sh "$B"
check refused-reading-fails-at-once sh tests/host/test_refused.sh "$B"
check towplan-tables-chart-card sh tests/host/test_plan.sh "$B"
check rogue-node-sources sh tests/host/test_sources.sh "$B"
check built-in-test-flipped-table sh tests/host/test_bit.sh "$B"
[ -n "${SKIP_SLOW:-}" ] || check log-formats-independent-writers sh tests/host/test_logformats.sh "$B"
[ -n "${SKIP_SLOW:-}" ] || check fleet-recipe-parallel-sqlite sh tests/host/test_fleet.sh "$B"
# the identification on 100 synthetic records per case (tests/host/ident_accuracy.c's targets);
# TOW_IDENT_QUICK (make asan): 5 records a case, the chain run without judging its statistics
# on both cores: two shards of the cases at once
[ -n "${SKIP_SLOW:-}" ] || check ident-accuracy-synthetic both "$B/tests/ident_accuracy --shard 0/2 ${TOW_IDENT_QUICK:+--records 5 --no-targets}" \
    "$B/tests/ident_accuracy --shard 1/2 ${TOW_IDENT_QUICK:+--records 5 --no-targets}"
# the damping watch on 100 synthetic records per case (tests/host/watch_accuracy.c's targets)
[ -n "${SKIP_SLOW:-}" ] || check watch-accuracy-synthetic both "$B/tests/watch_accuracy --shard 0/2 ${TOW_IDENT_QUICK:+--records 3 --no-targets}" \
    "$B/tests/watch_accuracy --shard 1/2 ${TOW_IDENT_QUICK:+--records 3 --no-targets}"
# the forced response on 100 synthetic records per level (tests/host/frf_accuracy.c's targets), a level a core
[ -n "${SKIP_SLOW:-}" ] || check frf-accuracy-synthetic both "$B/tests/frf_accuracy --level 0 ${TOW_IDENT_QUICK:+--records 3 --no-targets}" \
    "$B/tests/frf_accuracy --level 1 ${TOW_IDENT_QUICK:+--records 3 --no-targets}"
[ -n "${SKIP_SLOW:-}" ] || check towid-verdict-and-bad-input sh tests/host/test_towid.sh "$B"
check towsim-fly-linearisation sh tests/host/test_fly.sh "$B"
check slcan-python-can-peer sh tests/host/test_slcan.sh "$B"
# towid on two 30-minute flights of each drag law: never the other drag law (make fly-verdict: 20, the targets;
# TOW_FLY_SEEDS (make asan): one)
[ -n "${SKIP_SLOW:-}" ] || check towid-on-flights sh tests/host/fly_verdict.sh "$B" "${TOW_FLY_SEEDS:-2}"
# the same with the winch's multisine in place of the pulses (towid's forced response), each flight's
# own drag law named, and full drag's of seed 44 (not under ASan, TOW_IDENT_QUICK: test_fly's full-drag
# multisine flight runs the forced path there)
[ -n "${SKIP_SLOW:-}${TOW_IDENT_QUICK:-}" ] || check towid-on-multisine-flights env FLY_EXCITE=multisine FLY_NAMED=1 FLY_ALSO_FULL=44 sh tests/host/fly_verdict.sh "$B" \
    "${TOW_FLY_SEEDS:-2}"
# deployment: the install tree, the package, the arm64 build, the fleet
# recipe over ssh hosts (not again under ASan: SKIP_DEPLOY)
if [ -z "${SKIP_DEPLOY:-}" ]; then
    check fleet-recipe-over-ssh sh tests/host/test_fleet_ssh.sh "$B"
    check install-man-units sh tests/host/test_install.sh "$B"
    check debian-package-lintian sh tests/host/test_deb.sh "$B"
    check arm64-cross-bit-exact sh tests/host/test_arm64.sh "$B"
fi
