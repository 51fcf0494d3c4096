# suite_host.sh - sourced by run_all.sh: the host programs' checks.
check example-log-regenerates sh tests/t_example_log.sh "$B"
check replay-candump-equals-csv sh tests/t_replay_equiv.sh "$B"
check replay-bad-lines sh tests/t_replay_errors.sh "$B"
check ini-errors sh tests/t_ini_errors.sh "$B"
check integrate-confirms-limit sh tests/t_integrate.sh "$B"
check plot-written sh tests/t_plot.sh "$B"
check dbc-independent-decoder sh tests/t_dbc.sh "$B"
check replay-progress-bar sh tests/t_progress.sh "$B"
