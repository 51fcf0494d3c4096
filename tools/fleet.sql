-- fleet.sql - the chief pilot's questions, in plain SQL over the table
-- tools/fleet.sh fills (one row per sortie; columns: docs/fleet.md, the JSON keys docs/interface.md).
--   sqlite3 -header -column fleet.db < tools/fleet.sql

-- 1. Sorties with any time outside the advised band, longest first
SELECT log, body, round(time_outside_s, 1) AS outside_s, round(first_outside_t_s, 1) AS first_at_s
FROM sorties WHERE time_outside_s > 0 ORDER BY time_outside_s DESC, log;

-- 2. The worst margin per body, and the sortie it was in
SELECT body, round(min(worst_margin), 3) AS worst_margin, log, round(worst_margin_t_s, 1) AS at_s,
       count(*) AS sorties
FROM sorties GROUP BY body ORDER BY body;

-- 3. Time in NO_SAFE_RANGE per month (UTC, by the log's first time stamp)
SELECT month, count(*) AS sorties, round(sum(no_safe_range_s), 1) AS no_safe_range_s,
       sum(no_safe_range_s > 0) AS sorties_with_it
FROM sorties GROUP BY month ORDER BY month;
