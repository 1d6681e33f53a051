"""Storm-surge records: parsing, bad rows, statistics, exceedances, extreme-value fit.

Every record here is built by the test itself (no data ships with the package).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from scipy import stats

from hyparshield.checks.surge import (
    fit_return_levels,
    gumbel_mle,
    parse_surge_csv,
    read_surge_csv,
)


def _csv(heights, years, header: bool = True) -> str:
    rows = ["date,name,location,height_m"] if header else []
    rows += [f"{y}-09-{1 + i % 28:02d},Storm {i},Test Harbour,{h:.3f}"
             for i, (h, y) in enumerate(zip(heights, years, strict=True))]
    return "\n".join(rows) + "\n"


def test_statistics_and_exceedances_of_a_built_record(tmp_path):
    h = np.array([1.2, 2.5, 3.1, 0.8, 5.9, 2.2, 2.3, 4.4])
    years = [1900, 1910, 1910, 1935, 1954, 1960, 1985, 2012]
    path = tmp_path / "surge.csv"
    path.write_text(_csv(h, years))
    rec = read_surge_csv(path)
    s = rec.stats()
    assert s["count"] == 8 and s["first_year"] == 1900 and s["last_year"] == 2012
    assert math.isclose(s["mean"], h.mean()) and math.isclose(s["median"], np.median(h))
    assert s["max"] == 5.9 and s["largest_event"] == "Storm 4"
    assert math.isclose(s["rate_per_year"], 8 / 113)
    assert rec.exceedances([1.0, 2.3, 6.0]) == {1.0: 7, 2.3: 4, 6.0: 0}
    assert rec.events[0].location == "Test Harbour"


def test_no_header_other_column_order_and_comments():
    text = "# a comment\n1938-09-21,A,X,2.5\n1954,B,Y,3.0\n\n1960/09/12,C,Z,1.0\n"
    rec = parse_surge_csv(text)
    assert rec.heights.tolist() == [2.5, 3.0, 1.0] and rec.events[1].date.year == 1954
    rec2 = parse_surge_csv("Height (m),Location,Event,Date\n2.0,P,Q,2000-01-02\n")
    assert rec2.events[0].name == "Q" and rec2.heights[0] == 2.0


def test_bad_rows_are_reported_with_their_line_numbers():
    text = ("date,name,location,height\n"
            "1938-09-21,A,X,2.5\n"
            "1938-13-40,B,X,2.0\n"      # line 3: bad date
            "1940-08-01,C,X,tall\n"     # line 4: not a number
            "1941-08-01,D,X\n"          # line 5: too few columns
            "1942-08-01,E,X,-1.0\n"     # line 6: negative
            "1943-08-01,F,X,nan\n"      # line 7: not finite
            "1944-08-01,G,X,1.5\n")
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        rec = parse_surge_csv(text, "t.csv")
    assert [n for n, _ in rec.skipped] == [3, 4, 5, 6, 7]
    assert "line 3" in str(w[0].message) and rec.heights.tolist() == [2.5, 1.5]
    with pytest.raises(ValueError, match=r"5 bad row\(s\): line 3: date '1938-13-40'.*line 4: height 'tall'"):
        parse_surge_csv(text, "t.csv", strict=True)


@pytest.mark.parametrize("text, match", [
    ("", "is empty"),
    ("   \n\n", "is empty"),
    ("date,name,location,height\n", "no readable row"),
    ("date,name,height\n2000-01-01,A,1.0\n", "lacks column"),
    ("x,y\n1,2\n", "no readable row"),
    ("2000-01-01,A,B,1.0\x00\x00", "not a text CSV"),
])
def test_empty_or_malformed_files_raise_clear_errors(text, match):
    with pytest.raises(ValueError, match=match):
        parse_surge_csv(text)


def test_missing_and_binary_files(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        read_surge_csv(tmp_path / "nope.csv")
    p = tmp_path / "bin.csv"
    p.write_bytes(b"\xff\xfe\xfa\x00\x81")
    with pytest.raises(ValueError, match="not"):
        read_surge_csv(p)


def test_gumbel_mle_matches_scipy():
    x = np.random.default_rng(3).gumbel(2.0, 0.7, size=(3, 60))
    mu, beta = gumbel_mle(x)
    for i in range(3):
        ref = stats.gumbel_r.fit(x[i])
        assert np.allclose([mu[i], beta[i]], ref, rtol=1e-6)


def test_fit_recovers_a_known_compound_poisson_gumbel_model():
    """2,000 events over 1,000 years (λ = 2 /yr) from Gumbel(μ = 2 m, β = 0.5 m).

    Exact 100-year level: λ(1 − F(x)) = −ln(1 − 1/100) → x = μ − β ln(−ln(1 − q)).
    """
    rng = np.random.default_rng(11)
    n, years = 2000, 1000
    h = rng.gumbel(2.0, 0.5, n)
    rec = parse_surge_csv(_csv(h, rng.integers(1000, 2000, n)))
    fit = fit_return_levels(rec, return_periods=[10, 100], period_years=years, n_boot=300)
    q = -math.log(1 - 1 / 100) / 2.0
    exact = 2.0 - 0.5 * math.log(-math.log(1 - q))
    assert abs(fit.return_levels[1] - exact) / exact < 0.03
    assert fit.ci_low[1] < exact < fit.ci_high[1]
    assert np.all(fit.ci_low < fit.return_levels) and np.all(fit.return_levels < fit.ci_high)
    assert np.allclose(fit.return_period(fit.return_levels), [10, 100], rtol=1e-8)
    d = fit.to_dict()
    assert d["ci_method"].startswith("non-parametric bootstrap") and len(d["return_levels"]) == 2


def test_gev_and_annual_basis_and_bad_arguments():
    rng = np.random.default_rng(5)
    h = rng.gumbel(2.0, 0.6, 80)
    rec = parse_surge_csv(_csv(h, rng.integers(1900, 2010, 80)))
    g = fit_return_levels(rec, "gev", n_boot=20)
    assert len(g.params) == 3 and np.all(np.diff(g.return_levels) > 0)
    a = fit_return_levels(rec, basis="annual", n_boot=50)
    assert a.rate == 1.0 and a.sample.size == len({e.date.year for e in rec.events})
    with pytest.raises(ValueError, match="distribution"):
        fit_return_levels(rec, "weibull")
    with pytest.raises(ValueError, match="return_periods"):
        fit_return_levels(rec, return_periods=[0.5])
    with pytest.raises(ValueError, match="at least 5"):
        fit_return_levels(parse_surge_csv(_csv([1.0, 2.0, 3.0], [1950, 1951, 1952])))


def test_plots_return_axes_with_the_design_heights():
    import matplotlib.pyplot as plt

    rng = np.random.default_rng(2)
    rec = parse_surge_csv(_csv(rng.gumbel(2.0, 0.6, 40), rng.integers(1900, 2010, 40)))
    marks = {"0.5 h*": 3.7, "0.75 h*": 5.6}
    for ax in (rec.plot_histogram(design_heights=marks), rec.plot_timeseries(design_heights=marks),
               fit_return_levels(rec, n_boot=50).plot(design_heights=marks)):
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert any("0.75 h* = 5.60 m" in t for t in labels)
        plt.close(ax.figure)


def test_heights_in_mm_are_refused_and_the_histogram_stays_bounded(tmp_path):
    """Issue 16 defect 1: heights of 1e6 m (or typed in mm) made millions of histogram bins and `design --surge`
    never finished. A height above MAX_SURGE (20 m, beyond any storm surge on record) is a bad row naming the
    bound; a record all in mm has no readable row; the histogram draws at most MAX_BINS bins."""
    import time

    import matplotlib

    matplotlib.use("Agg")
    from hyparshield.checks.surge import MAX_BINS, MAX_SURGE, SurgeEvent, SurgeRecord, read_surge_csv

    p = tmp_path / "mixed.csv"
    p.write_text("date,name,location,height\n1938-09-21,A,X,3.1\n1954-08-31,B,X,1000000\n1960-09-12,C,X,2.2\n")
    with pytest.warns(UserWarning, match=r"line 3: height '1000000' m is above 20 m"):
        rec = read_surge_csv(p)
    assert len(rec.events) == 2 and MAX_SURGE == 20.0
    mm = tmp_path / "mm.csv"
    mm.write_text("date,name,location,height\n1938-09-21,A,X,3100\n1954-08-31,B,X,2400\n")
    with pytest.raises(ValueError, match=r"no readable row .*heights in mm or ft\?"):
        read_surge_csv(mm)
    big = SurgeRecord([SurgeEvent(rec.events[0].date, "Z", "X", 19.9), *rec.events], "built")
    t = time.perf_counter()
    ax = big.plot_histogram(bin_width=1e-6)
    assert len(ax.patches) <= MAX_BINS + 1 and time.perf_counter() - t < 10
