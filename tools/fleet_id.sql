-- fleet_id.sql - which model the air obeys, pooled over every sortie of a
-- body (tools/fleet.sh's tables identified, modes and sorties; the columns:
-- docs/fleet.md), per airspeed band of 10 m/s; the same rule as towid's
-- verdict (docs/identification.md, host_sim/ident/tow_verdict.h): each
-- measured, named mode of an ambient segment (a decay's are listed, not
-- weighed) its distance from each model's damping in standard
-- deviations (its 90 % interval's half on the prediction's side over
-- 1.645); per model their chi-square over the modes every model predicts
-- (compared_chi2: the models weighed on the same modes) and over every mode
-- it predicts (chi2, against its 99 % point); the best model on the
-- compared modes named when its own chi2 is below its 99 % point (else the
-- best of its drag law within its own 99 % point and the compared modes',
-- or "neither") and every model of the other drag law is at least 6.63
-- worse than the one named; drag_law the named
-- model's ("quasi-static": the paper, the lumped and the heavy wire; "full":
-- full drag, light or heavy).
--   sqlite3 -header -column fleet.db < tools/fleet_id.sql

-- 1. The pooled verdict per body and airspeed band
WITH models(model, family) AS (VALUES ('paper', 0), ('lumped_quasi_static', 0), ('lumped_full_drag', 1),
                                      ('heavy_wire', 0), ('heavy_wire_full_drag', 1)),
obs AS (
    SELECT m.rowid AS id, s.body, CAST(m.tas_mps / 10 AS INTEGER) * 10 AS band, m.zeta, m.zeta_lo, m.zeta_hi,
           x.model, x.family,
           CASE x.model WHEN 'paper' THEN m.paper_zeta WHEN 'lumped_quasi_static' THEN m.lumped_quasi_static_zeta
                        WHEN 'lumped_full_drag' THEN m.lumped_full_drag_zeta WHEN 'heavy_wire' THEN m.heavy_wire_zeta
                        ELSE m.heavy_wire_full_drag_zeta END AS pred
    FROM modes m JOIN sorties s USING (log) CROSS JOIN models x
    WHERE m.kind = 'ambient' AND m.status != 'not enough data' AND m.name != 'unmatched' AND m.zeta_lo IS NOT NULL),
dist AS (
    SELECT id, body, band, model, family,
           (pred - zeta) / ((CASE WHEN pred >= zeta THEN zeta_hi - zeta ELSE zeta - zeta_lo END) / 1.645) AS d
    FROM obs WHERE pred IS NOT NULL AND (CASE WHEN pred >= zeta THEN zeta_hi - zeta ELSE zeta - zeta_lo END) > 0),
every AS (
    SELECT id FROM dist GROUP BY id HAVING count(*) = (SELECT count(*) FROM models)),
sums AS (
    SELECT body, band, model, family, count(*) AS n, sum(d * d) AS chi2,
           sum(CASE WHEN id IN (SELECT id FROM every) THEN 1 ELSE 0 END) AS nc,
           sum(CASE WHEN id IN (SELECT id FROM every) THEN d * d ELSE 0 END) AS chi2c
    FROM dist GROUP BY body, band, model),
ks(k) AS (SELECT 1 UNION ALL SELECT k + 1 FROM ks WHERE k < (SELECT max(n) FROM sums)),
chi2_99(k, limit99) AS ( -- the chi-square's 99 % point for k (Wilson and Hilferty)
    SELECT k, k * pow(1 - 2.0 / (9 * k) + 2.3263478740408408 * sqrt(2.0 / (9 * k)), 3) FROM ks),
per AS ( -- limit99 the 99 % point of a model's own modes, limit99c of the compared ones
    SELECT s.*, a.limit99, c.limit99 AS limit99c
    FROM sums s JOIN chi2_99 a ON a.k = s.n LEFT JOIN chi2_99 c ON c.k = s.nc),
ranked AS (
    SELECT *, row_number() OVER (PARTITION BY body, band ORDER BY chi2c) AS r FROM per),
first AS (SELECT * FROM ranked WHERE r = 1),
alt AS ( -- where the first misses its own 99 % point: the others of its drag law within theirs and the compared modes'
    SELECT p.*, row_number() OVER (PARTITION BY p.body, p.band ORDER BY p.chi2c) AS ra
    FROM per p JOIN first f ON p.body = f.body AND p.band = f.band AND p.family = f.family AND p.model != f.model
    WHERE f.chi2 > f.limit99 AND p.chi2 <= p.limit99 AND p.chi2c <= p.limit99c),
cand AS ( -- 0 the first, 1 its stand-in, 2 the first missing its point with none (neither)
    SELECT *, 0 AS pri FROM first WHERE chi2 <= limit99
    UNION ALL SELECT *, 1 FROM alt WHERE ra = 1
    UNION ALL SELECT *, 2 FROM first),
best AS (
    SELECT b.*, (SELECT min(o.chi2c) FROM per o WHERE o.body = b.body AND o.band = b.band AND o.family != b.family)
                AS other
    FROM (SELECT *, row_number() OVER (PARTITION BY body, band ORDER BY pri) AS rc FROM cand) b WHERE rc = 1)
SELECT body, band AS tas_band_mps, nc AS compared_modes, model AS best, round(chi2c, 2) AS compared_chi2,
       round(other, 2) AS other_drag_law_chi2, n AS modes, round(chi2, 2) AS chi2, round(limit99, 2) AS limit99,
       CASE WHEN nc = 0 THEN 'not enough data' WHEN pri = 2 THEN 'neither'
            WHEN other IS NULL OR other - chi2c < 6.63 THEN 'not enough data' ELSE model END AS verdict,
       CASE WHEN nc = 0 OR pri = 2 OR other IS NULL OR other - chi2c < 6.63 THEN NULL
            WHEN family = 1 THEN 'full' ELSE 'quasi-static' END AS drag_law
FROM best ORDER BY body, band;

-- 2. Each sortie's own verdict, and how many modes it measured
SELECT s.body, i.log, i.verdict, i.segments, i.modes FROM identified i JOIN sorties s USING (log) ORDER BY s.body, i.log;
