-- fleet_id.sql - which model the air obeys, pooled over every sortie of a
-- body (tools/fleet.sh's tables identified, modes and sorties; the columns:
-- docs/fleet.md), per airspeed band of 10 m/s; the same rule as towid's
-- verdict (docs/identification.md): each measured, named mode's distance
-- from each model's damping in standard deviations (its 90 % interval's
-- half on the prediction's side over 1.645), their chi-square per model,
-- the best model named when below its 99 % point and every model of the
-- other drag law at least 6.63 worse.
--   sqlite3 -header -column fleet.db < tools/fleet_id.sql

-- 1. The pooled verdict per body and airspeed band
WITH models(model, family) AS (VALUES ('paper', 0), ('lumped_quasi_static', 0), ('lumped_full_drag', 1),
                                      ('heavy_wire', 0)),
obs AS (
    SELECT s.body, CAST(m.tas_mps / 10 AS INTEGER) * 10 AS band, m.zeta, m.zeta_lo, m.zeta_hi, x.model, x.family,
           CASE x.model WHEN 'paper' THEN m.paper_zeta WHEN 'lumped_quasi_static' THEN m.lumped_quasi_static_zeta
                        WHEN 'lumped_full_drag' THEN m.lumped_full_drag_zeta ELSE m.heavy_wire_zeta END AS pred
    FROM modes m JOIN sorties s USING (log) CROSS JOIN models x
    WHERE m.status != 'not enough data' AND m.name != 'unmatched' AND m.zeta_lo IS NOT NULL),
dist AS (
    SELECT body, band, model, family,
           (pred - zeta) / ((CASE WHEN pred >= zeta THEN zeta_hi - zeta ELSE zeta - zeta_lo END) / 1.645) AS d
    FROM obs WHERE pred IS NOT NULL AND zeta_hi > zeta AND zeta > zeta_lo),
per AS (
    SELECT body, band, model, family, count(*) AS n, sum(d * d) AS chi2,
           count(*) * pow(1 - 2.0 / (9 * count(*)) + 2.3263478740408408 * sqrt(2.0 / (9 * count(*))), 3) AS limit99
    FROM dist GROUP BY body, band, model),
ranked AS (
    SELECT *, row_number() OVER (PARTITION BY body, band ORDER BY n DESC, chi2) AS r,
           max(n) OVER (PARTITION BY body, band) AS most FROM per),
best AS (
    SELECT b.*, (SELECT min(o.chi2) FROM per o WHERE o.body = b.body AND o.band = b.band AND o.family != b.family
                                                 AND o.n = b.n) AS other FROM ranked b WHERE r = 1)
SELECT body, band AS tas_band_mps, n AS modes, model AS best, round(chi2, 2) AS chi2, round(limit99, 2) AS limit99,
       round(other, 2) AS other_drag_law_chi2,
       CASE WHEN chi2 > limit99 THEN 'neither' WHEN other IS NULL OR other - chi2 < 6.63 THEN 'not enough data'
            ELSE model END AS verdict
FROM best ORDER BY body, band;

-- 2. Each sortie's own verdict, and how many modes it measured
SELECT s.body, i.log, i.verdict, i.segments, i.modes FROM identified i JOIN sorties s USING (log) ORDER BY s.body, i.log;
