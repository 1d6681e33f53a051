"""The self-contained HTML report of a design run (figures embedded as base64 PNG).

:func:`render_report` turns a :class:`~hyparshield.checks.design.DesignResult` into
one HTML string with no external resources; :func:`write_report` writes it
(and ``summary.json``) atomically into a folder. Every section carries an
``id`` and every figure a ``data-figure`` name, so tests (and scripts) can
check what a report holds without a browser: :data:`SECTIONS` and
:func:`expected_figures`.
"""

from __future__ import annotations

import base64
import dataclasses
import datetime as dt
import html
import io
import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hyparshield import __version__
from hyparshield._io import write_text_atomic

if TYPE_CHECKING:
    from hyparshield.checks.design import DesignResult
    from hyparshield.structure.fem.result import FemResult

_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;max-width:1100px;margin:2em auto;
color:#222;line-height:1.45;padding:0 1em}
h1{margin-bottom:.2em}h2{border-bottom:2px solid #ddd;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:.8em 0}td,th{border:1px solid #ccc;padding:.3em .7em;text-align:right}
th{background:#f3f3f3}td:first-child,th:first-child{text-align:left}
.pass{color:#0a6b2d;font-weight:bold}.fail{color:#b00020;font-weight:bold}
figure{display:inline-block;margin:.6em;vertical-align:top}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:.9em;color:#555;max-width:520px}.note{color:#555;font-size:.92em}
nav.toc{background:#f7f7f7;border:1px solid #ddd;padding:.5em 1em;display:inline-block}
nav.toc ol{margin:.3em 0;padding-left:1.4em}
"""


def _png(fig: Any) -> str:
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _figure(name: str, caption: str, draw: Any) -> str:
    """Run ``draw()`` (returns an Axes), embed its figure; a failing figure becomes a note, not a crash."""
    try:
        ax = draw()
        data = _png(ax.figure)
    except Exception as exc:  # a figure must never sink the report
        return f'<p class="note" data-figure-missing="{name}">figure {html.escape(name)} unavailable: ' \
               f'{html.escape(str(exc))}</p>'
    return (f'<figure><img data-figure="{name}" alt="{html.escape(caption)}" '
            f'src="data:image/png;base64,{data}"><figcaption>{html.escape(caption)}</figcaption></figure>')


def _table(rows: list[tuple[Any, ...]], header: tuple[str, ...] | None = None, cls: str = "") -> str:
    out = [f'<table class="{cls}">']
    if header:
        out.append("<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>")
    for row in rows:
        cells = []
        for v in row:
            s = html.escape(str(v))
            if s in ("PASS", "FAIL"):
                s = f'<span class="{s.lower()}">{s}</span>'
            cells.append(f"<td>{s}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


def _kn(v: float) -> str:
    return "—" if v is None or not math.isfinite(v) else f"{v / 1e3:,.2f}"


def expected_figures(result: DesignResult) -> list[str]:
    """The ``data-figure`` names a report of ``result`` holds."""
    names = ["panel", "force_polygon", "moments_mu", "moments_mv", "mk_column", "mk_strip"]
    if result.surge is not None:
        names += ["surge_histogram", "surge_timeseries"]
        if result.surge_fit is not None:
            names.append("surge_return_levels")
    if result.goda is not None:
        names += ["goda_profile"]
        if result.waves is not None:
            names += ["moments_mv_waves"]
    if result.sph_waves:
        names += ["moments_mv_sph_waves"]
    return names


def _section(sid: str, title: str, body: str) -> str:
    return f'<section id="{sid}"><h2>{html.escape(title)}</h2>{body}</section>'


def _summary(result: DesignResult) -> str:
    from hyparshield.checks.design import summary_rows

    verdict = result.verdict
    notes = "".join(f'<p class="note">{html.escape(n)}</p>' for n in result.notes)
    f = result.hydrostatic.fem
    crit = max(result.hydrostatic.checks, key=lambda c: c.ratio)
    where = _where(f, "mu" if f.max_mu >= f.max_mv else "mv") if "panel" in crit.name else "at the column"
    hd = result.hold_down()
    hold = (f"<p>Base hold-down: <b>{hd['force'] / 1e3:,.1f} kN</b> for the full panel "
            f"({hd['per_metre'] / 1e3:,.2f} kN/m along the base), from the {html.escape(hd['route'])}: "
            f"{html.escape(hd['why'])}.</p>") if hd["force"] > 0 else \
        f"<p>Base hold-down: none ({html.escape(hd['why'])}).</p>"
    return (f'<p style="font-size:1.3em">Overall: <span class="{verdict.lower()}">{verdict}</span> — critical: '
            f"{html.escape(crit.name)}, demand/capacity = <b>{crit.ratio:.2f}</b> {html.escape(where)} "
            f"(capacity = {html.escape(result.settings.capacity)} moment; supports: base = {html.escape(f.base)}, "
            f"vertex = {html.escape(f.vertex)}).</p>"
            + _table(summary_rows(result), ("quantity", "value (demand / capacity = ratio)", "verdict")) + hold
            + _supports_table(result) + notes)


def _supports_table(result: DesignResult) -> str:
    """Demand/capacity of each check under the default and the other support models, and what it means."""
    if not result.variants:
        return ""
    from hyparshield.structure.fem.supports import BASE_MODELS, VERTEX_MODELS

    cases = (result.hydrostatic, *result.variants)
    header = ("support model", *(c.name for c in result.hydrostatic.checks), "Vc (kN)", "verdict")
    rows = []
    for i, lc in enumerate(cases):
        label = f"base = {lc.fem.base}, vertex = {lc.fem.vertex}" + (" (design)" if i == 0 else "")
        rows.append((label, *(f"{c.ratio:.2f}" for c in lc.checks), _kn(lc.demands["Vc"]),
                     "PASS" if lc.passes else "FAIL"))
    z = result.settings.zones()
    legend = "; ".join(f"{k}: {v}" for k, v in {**{f"base {k}": v for k, v in BASE_MODELS.items()},
                                                **{f"vertex {k}": v for k, v in VERTEX_MODELS.items()}}.items())
    return ("<h3>How much rides on the supports</h3>"
            + _table(rows, header)
            + f"<p>{html.escape(result.support_sentence())}</p>"
            + f'<p class="note">Support models — {html.escape(legend)}. Design moments are taken outside the '
              f"support zones: a band {z.base:g} m wide along the base and a {z.vertex:g} m square around the "
              "vertex (hatched on the moment maps).</p>")


def _panel(result: DesignResult) -> str:
    from hyparshield.geometry import plot_panel

    d = result.panel.derived()
    rows = [("θ1* (°)", f"{d['theta_star_deg']:.2f}"), ("h* (m)", f"{d['h_star']:.3f}"), ("db (m)", f"{d['db']:.3f}"),
            ("A (m²)", f"{d['area']:.2f}"), ("r/A (1/m)", f"{d['r_over_area']:.4f}"),
            ("Vp (m³)", f"{d['volume']:.3f}"), ("true thickness at vertex (mm)",
                                                f"{d['true_thickness_vertex'] * 1e3:.1f}")]
    rows = [(k, v) for k, v in (("b1, b2, c, r, h (m)", ", ".join(f"{result.panel.to_dict()[k]:g}"
                                                                    for k in ("b1", "b2", "c", "r", "h"))),
                                 ("tpv, tpe (m)", f"{result.panel.tpv:g}, {result.panel.tpe:g}"))] + rows
    return _table(rows, ("quantity", "value")) + _figure("panel", "The deployed panel with its hinges",
                                                         lambda: plot_panel(result.panel))


def _uplift(result: DesignResult) -> str:
    from hyparshield.checks.uplift.polygon import plot_force_polygon

    r, q = result.closed_form, result.query
    rows = [("Base-X (kN)", _kn(r.base_x)), ("Base-Z (kN)", _kn(r.base_z)), ("Vertex-Z (kN)", _kn(r.vertex_z)),
            ("Half-Panel-Y (kN)", _kn(r.half_y)), ("FEM Base-Z (kN)", _kn(result.hydrostatic.fem.forces.base_z)),
            ("uplift (Base-Z < 0)", "YES" if r.base_z < 0 else "no"),
            ("largest hw without uplift (m)", f"{q.water.hw:.3f}"),
            ("smallest r/A without uplift at hw (1/m)", "none in range" if q.rise.r_over_area is None
             else f"{q.rise.r_over_area:.4f}")]
    return (_table(rows, ("quantity (closed form unless noted)", "value"))
            + _figure("force_polygon", "Force polygon: resultant, vertex and base reactions meet in one point",
                      lambda: plot_force_polygon(result.polygon)))


def _where(fem: FemResult, comp: str) -> str:
    pk = fem.moments.peaks() if fem.moments is not None else {}
    if f"max_{comp}_lam1" not in pk:
        return ""
    c = float(fem.mesh.nodes[:, 1].max() - fem.mesh.nodes[:, 1].min())  # half width (m)
    return (f"at y = ±{pk[f'max_{comp}_lam1'] * c:.2f} m, s2 = {pk[f'max_{comp}_s2']:.2f} "
            "(0 base edge, 1 spine, 2 top edge)")


def _demands(result: DesignResult) -> str:
    from hyparshield.structure.fem import plot_moments

    lc = result.hydrostatic
    f = lc.fem
    z = result.settings.zones()
    cap = next((c.capacity for c in lc.checks if c.unit == "N·m/m"), None)  # the strip's, per metre
    rows = [("FEM mesh", f"{f.cells} × {f.cells} cells per quadrant, {f.layers} layers, "
                         f"{f.to_dict()['n_bricks']} bricks (half model), {f.runtime_s:.1f} s"),
            ("supports", f"base = {f.base}, vertex = {f.vertex}"
                         + (f" ({f.head_size * 1e3:.0f} mm column head)" if f.head_size else "")),
            ("support zones left out (m)", f"{z.base:g} along the base, {z.vertex:g} square at the vertex"),
            ("column spring kv (half model, kN/m)", f"{f.spring_k / 1e3:,.0f}"),
            ("Nc, column axial (kN)", _kn(lc.demands["Nc"])), ("Vc, column shear (kN)", _kn(lc.demands["Vc"])),
            ("Mc = Vc·H, column moment (kN·m)", _kn(lc.demands["Mc"])),
            ("max |Mu|, 1 m average (kN·m/m)", f"{_kn(f.max_mu)} {_where(f, 'mu')}"),
            ("max |Mv|, 1 m average (kN·m/m)", f"{_kn(f.max_mv)} {_where(f, 'mv')}")]
    sh = result.shell
    check = ""
    if sh is not None:
        pm, ps = max(f.max_mu, f.max_mv), max(sh.max_mu, sh.max_mv)
        check = (f'<p>Independent check (the shell model, {html.escape(sh.element)} on the mid-surface, same loads '
                 f"and supports): Nc {_kn(sh.nc)} kN ({100 * (sh.nc / f.nc - 1):+.2f} %), Vc {_kn(abs(sh.vc))} kN "
                 f"({100 * (abs(sh.vc) / abs(f.vc) - 1):+.1f} %), design moment {_kn(ps)} kN·m/m "
                 f"({100 * (ps / pm - 1):+.1f} % against the brick's {_kn(pm)}).</p>")
    return (_table(rows, ("demand (hydrostatic)", "value")) + check
            + _figure("moments_mu", "Mu (across the panel), kN·m/m; hatched: the support zones left out of the "
                      "design moment; ×: the 1 m-averaged peak; black line: the strip's capacity",
                      lambda: plot_moments(f, "mu", capacity=cap))
            + _figure("moments_mv", "Mv (up the panel), kN·m/m; hatched: support zones; ×: peak; black line: "
                      "capacity", lambda: plot_moments(f, "mv", capacity=cap)))


def _capacities(result: DesignResult) -> str:
    curves = [("column", result.hydrostatic.column_mc), ("panel strip", result.strip_mc)]
    if result.waves is not None:
        curves.append(("column (with waves)", result.waves.column_mc))
    rows = []
    for name, mc in curves:
        unit = "kN·m/m" if name == "panel strip" else "kN·m"
        rows.append((name, f"{mc.axial_load / 1e3:,.1f}", f"{_kn(mc.yield_moment)} {unit}",
                     f"{mc.yield_curvature * 1e3:.2f}" if math.isfinite(mc.yield_curvature) else "—",
                     f"{_kn(mc.peak_moment)} {unit}", f"{mc.ultimate_curvature * 1e3:.2f}", mc.failure,
                     f"{mc.runtime_s:.1f} s"))
    from hyparshield.structure.section import bar_label

    s = result.settings
    col_bar = bar_label(s.column_bar) if s.column_bar_area is None else f"{s.column_bar_area * 1e6:.0f} mm²"
    strip_bar = bar_label(s.strip_bar) if s.strip_bar_area is None else f"{s.strip_bar_area * 1e6:.0f} mm²"
    text = (f"<p>Column {s.column_size * 1e3:.0f} mm square, {s.column_bars} {col_bar} bars, "
            f"{bar_label(s.tie_bar)} ties at "
            f"{s.tie_spacing * 1e3:.0f} mm, {s.cover * 1e3:.0f} mm clear cover; strip "
            f"{s.strip_width:g} m wide, {strip_bar} bars at "
            f"{s.strip_spacing * 1e3:.0f} mm at mid-depth. f'c = {s.fc / 1e6:g} MPa (Popovics–Thorenfeldt–Collins), "
            f"steel fy = {s.fy / 1e6:g} MPa, fu = {s.fu / 1e6:g} MPa, εsh = {s.esh:g}, εu = {s.eu:g}.</p>")
    return (text + _table(rows, ("section", "N (kN)", "first yield My", "κy (rad/km)", "peak M", "κu (rad/km)",
                                 "failure", "time"))
            + _figure("mk_column", "Column moment–curvature under Nc (circle: first yield)",
                      lambda: result.hydrostatic.column_mc.plot())
            + _figure("mk_strip", "Panel strip moment–curvature per metre (circle: first yield)",
                      lambda: result.strip_mc.plot(per_width=s.strip_width)))


def _surge(result: DesignResult) -> str:
    if result.surge is None:
        return '<p class="note">No storm-surge record given (use --surge FILE.csv).</p>'
    rec, fit = result.surge, result.surge_fit
    st = rec.stats()
    heights = result.design_heights()
    rows = [("events", st["count"]), ("period", f"{st['first_year']}–{st['last_year']}"),
            ("mean / median (m)", f"{st['mean']:.2f} / {st['median']:.2f}"), ("max (m)", f"{st['max']:.2f}"),
            ("bad rows skipped", len(rec.skipped))]
    rows += [(f"events above {k} = {v:.2f} m", rec.exceedances(v)[v]) for k, v in heights.items()]
    rows.append((f"events above hw = {result.hw:.2f} m", rec.exceedances(result.hw)[result.hw]))
    body = _table(rows, ("statistic", "value"))
    body += _figure("surge_histogram", "Histogram of the surge maxima with the candidate design heights",
                    lambda: rec.plot_histogram(design_heights=heights))
    body += _figure("surge_timeseries", "Surge maxima against time", lambda: rec.plot_timeseries(
        design_heights=heights))
    if fit is not None:
        rl = [(f"{t:g}", f"{v:.2f}", f"{lo:.2f} – {hi:.2f}") for t, v, lo, hi in
              zip(fit.return_periods, fit.return_levels, fit.ci_low, fit.ci_high, strict=True)]
        body += (f"<p>{html.escape(fit.distribution)} fit of the event maxima, Poisson arrivals at "
                 f"{fit.rate:.3f} events/year; {100 * fit.confidence:.0f} % non-parametric bootstrap intervals "
                 f"({fit.n_boot} resamples). Return period of hw: {float(fit.return_period(result.hw)):,.0f} "
                 "years.</p>" + _table(rl, ("return period (years)", "level (m)", "interval (m)")))
        body += _figure("surge_return_levels", "Return levels with bootstrap interval",
                        lambda: fit.plot(design_heights=heights))
    return body


def _waves(result: DesignResult) -> str:
    if result.goda is None:
        return '<p class="note">No wave condition given (use --waves H,T).</p>'
    from hyparshield.structure.fem import plot_moments

    g = result.goda
    rows = [(k, f"{v:.4g}") for k, v in (("L (m)", g.L), ("α1", g.alpha1), ("α2", g.alpha2), ("α3", g.alpha3),
                                          ("αI (Takahashi)", g.alpha_i), ("η* (m)", g.eta_star),
                                          ("p1 (kPa)", g.p1 / 1e3), ("p3 (kPa)", g.p3 / 1e3),
                                          ("pu (kPa)", g.pu / 1e3), ("force per metre (kN/m)", g.force / 1e3),
                                          ("moment per metre about the base (kN·m/m)", g.moment / 1e3))]
    hr, wr = result.closed_form, result.goda_reactions
    comp = [(label, _kn(getattr(hr, k)), _kn(getattr(wr, k))) for label, k in
            (("Base-X (kN)", "base_x"), ("Base-Z (kN)", "base_z"), ("Vertex-Z (kN)", "vertex_z"))]
    body = (_table(rows, ("Goda (2000) for the shield as a wall, h = h' = hw", "value"))
            + _table(comp, ("reaction", "hydrostatic (closed form)", "hydrostatic + Goda waves"))
            + _figure("goda_profile", "Goda wave pressure against elevation, beside the still-water hydrostatic",
                      lambda: g.plot()))
    if result.waves is not None:
        body += _figure("moments_mv_waves", "Mv under hydrostatic + wave load (kN·m/m)",
                        lambda: plot_moments(result.waves.fem, "mv"))
    return body


def _sph_waves(result: DesignResult) -> str:
    if not result.sph_waves:
        return ('<p class="note">No SPH wave loads given (run <code>hyparshield flume</code> with end = "panel", '
                "then <code>design --waves-from</code> its folder).</p>")
    from hyparshield.structure.fem import plot_moments

    rows = []
    for lc in result.sph_waves:
        dm = lc.demands
        worst = max(lc.checks, key=lambda c: c.ratio)
        rows.append((html.escape(lc.name), _kn(lc.fem.forces.base_x), _kn(lc.fem.forces.base_z),
                     f"{dm['Nc'] / 1e3:,.1f} / {dm['Vc'] / 1e3:,.1f}", f"{dm['max_panel_moment'] / 1e3:,.2f}",
                     f"{html.escape(worst.name)} {worst.ratio:.2f}", "PASS" if lc.passes else "FAIL"))
    gov = max(result.sph_waves, key=lambda lc: max(c.ratio for c in lc.checks))
    return ('<p>Load cases from the SPH wave flume with the umbrella at its end (hydrostatic and waves together, '
            "as the particles feel them): the time average over the steady window and the instants of the largest "
            "tipping moment about the base and of the largest uplift.</p>"
            + _table(rows, ("load case", "FEM Base-X (kN)", "FEM Base-Z (kN)", "Nc / Vc (kN)",
                            "largest panel moment (kN·m/m)", "largest demand/capacity", "verdict"))
            + _figure("moments_mv_sph_waves", f"Mv under the governing SPH load case, {html.escape(gov.name)} "
                      "(kN·m/m)", lambda: plot_moments(gov.fem, "mv")))


def _case(result: DesignResult) -> str:
    """The inputs the design ran on (SI units shown as engineers read them)."""
    p, s = result.panel, result.settings
    geo = [("b1, b2, c (m)", f"{p.b1:g}, {p.b2:g}, {p.c:g}"), ("rise r (m)", f"{p.r:g}"),
           ("vertex height h (m)", f"{p.h:g}"), ("projected thickness tpv, tpe (mm)",
                                                 f"{p.tpv * 1e3:g}, {p.tpe * 1e3:g}"),
           ("water height hw (m)", f"{result.hw:.3f} ({result.hw / p.h_star:.2f} h*)")]
    d = dataclasses.asdict(s) if dataclasses.is_dataclass(s) else {}
    skip = {"design_heights", "return_periods"}
    rows = [(k, _setting(v)) for k, v in d.items() if k not in skip and v is not None]
    return (_table(geo, ("panel and water", "value"))
            + _table(rows, ("[design] setting (SI: m, Pa, m²)", "value"))
            + '<p class="note">Settings not given in the case file take the defaults shown.</p>')


def _setting(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, tuple)):
        return ", ".join(_setting(x) for x in v)
    return str(v)


def _method(result: DesignResult) -> str:
    stages = [(k, f"{v:.2f}") for k, v in result.stages_s.items()]
    return ("<p>Demands from the OpenSees SSPbrick half-panel model under exact hydrostatic cell forces (plus "
            "Goda's wave pressure applied normal to the shield when waves are given), the column as a linear "
            "spring kv = 3EIc/h³ at the vertex. Capacities from moment–curvature analyses with concreteproperties: "
            "plane sections, perfect bond, Popovics–Thorenfeldt–Collins concrete, elastic–plateau–hardening steel; "
            "no confinement, no shear or tension stiffening by default. The differences from Response-2000 are "
            "listed in docs/section_analysis.md.</p>"
            f'<p class="note">Computed by hyparshield {html.escape(__version__)} on '
            f'{dt.datetime.now().strftime("%Y-%m-%d at %H:%M")}; the time each stage took:</p>'
            + _table(stages, ("stage", "time (s)")))


#: the report's sections in order: (id, title, the function that writes its body)
_PARTS = (("summary", "Summary", _summary), ("case", "The case", _case), ("panel", "Panel", _panel),
          ("uplift", "Uplift check", _uplift), ("demands", "FEM demands", _demands),
          ("capacities", "Section capacities (moment–curvature)", _capacities),
          ("surge", "Design water height from storm surges", _surge), ("waves", "Goda wave loads", _waves),
          ("sph_waves", "SPH wave loads (flume)", _sph_waves),
          ("method", "Method and provenance", _method))
#: the section ids, in order (what a rendered report must hold)
SECTIONS = tuple(sid for sid, _, _ in _PARTS)


def render_report(result: DesignResult) -> str:
    """The whole report as one self-contained HTML string."""
    body = "".join(_section(sid, title, fn(result)) for sid, title, fn in _PARTS)
    toc = ('<nav class="toc"><b>Contents</b><ol>'
           + "".join(f'<li><a href="#{sid}">{html.escape(title)}</a></li>' for sid, title, _ in _PARTS)
           + "</ol></nav>")
    title = f"hyparshield design report: {result.case}"
    return (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{_CSS}</style></head><body><h1>{html.escape(title)}</h1>"
            f"<p>hw = {result.hw:.3f} m ({result.hw / result.panel.h_star:.2f} h*) — verdict: "
            f'<span class="{result.verdict.lower()}">{html.escape(result.verdict)}</span></p>{toc}{body}'
            "</body></html>")


def write_report(result: DesignResult, out: str | Path) -> dict[str, Path]:
    """Write ``report.html`` and ``summary.json`` into folder ``out`` (atomically); returns their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    text = render_report(result)
    paths = {"report": write_text_atomic(out / "report.html", text),
             "summary": write_text_atomic(out / "summary.json", json.dumps(_jsonable(result.to_dict()), indent=2))}
    return paths


def _jsonable(o: Any) -> Any:
    import numpy as np

    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    if isinstance(o, np.generic):
        o = o.item()
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o
