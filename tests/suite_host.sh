# suite_host.sh - sourced by run_all.sh: the host programs' checks.
check example-log-regenerates sh tests/t_example_log.sh "$B"
check replay-candump-equals-csv sh tests/t_replay_equiv.sh "$B"
check replay-bad-lines sh tests/t_replay_errors.sh "$B"
check ini-errors sh tests/t_ini_errors.sh "$B"
check config-keys-doc-current python3 tools/mkconfig_doc.py --check firmware/tow_config.h docs/configuration.md
check integrate-confirms-limit sh tests/t_integrate.sh "$B"
# SKIP_SLOW (make check): the three slowest host checks, about 50 s together
[ -n "${SKIP_SLOW:-}" ] || check lumped-model-reproduces-39 sh tests/t_lumped.sh "$B"
check plot-written sh tests/t_plot.sh "$B"
check dbc-generated-canmatrix-decodes sh tests/t_dbc.sh "$B"
check replay-progress-bar sh tests/t_progress.sh "$B"
check cli-help-version-exit-codes sh tests/t_cli.sh "$B"
check interface-doc-is-the-programs sh tests/t_interface.sh "$B"
check assert-hook sh tests/t_assert.sh "$B"
check tension-monitor sh tests/t_monitor.sh "$B"
check refused-reading-fails-at-once sh tests/t_refused.sh "$B"
check towplan-tables-chart-card sh tests/t_plan.sh "$B"
check rogue-node-sources sh tests/t_sources.sh "$B"
check built-in-test-flipped-table sh tests/t_bit.sh "$B"
[ -n "${SKIP_SLOW:-}" ] || check log-formats-independent-writers sh tests/t_logformats.sh "$B"
[ -n "${SKIP_SLOW:-}" ] || check fleet-recipe-parallel-sqlite sh tests/t_fleet.sh "$B"
# deployment: the install tree, the package, the arm64 build, the fleet
# recipe over ssh hosts (not again under ASan: SKIP_DEPLOY)
if [ -z "${SKIP_DEPLOY:-}" ]; then
    check fleet-recipe-over-ssh sh tests/t_fleet_ssh.sh "$B"
    check install-man-units sh tests/t_install.sh "$B"
    check debian-package-lintian sh tests/t_deb.sh "$B"
    check arm64-cross-bit-exact sh tests/t_arm64.sh "$B"
fi
