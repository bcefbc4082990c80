"""Writing the report: tables/*.csv, index.html (one self-contained page) and summary.md."""
import csv
import html
import math

import paper_values as pv
from content import ReportTable
from verdicts import HEADER, fmt

CASE_HEADER = ["case", "status", "outcome", "sim s", "wall s"]

CSS = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1200px; color: #222; padding: 0 16px; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 18px; margin-top: 32px; border-bottom: 1px solid #ccc; }
h3 { font-size: 15px; margin-bottom: 4px; }
.meta, .note { color: #555; font-size: 13px; }
table { border-collapse: collapse; margin: 8px 0 4px; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.crit { color: #666; font-size: 12px; }
.v-ok { background: #dff0d8; } .v-differs { background: #fcf0cf; }
.v-failed { background: #f6d5d5; } .v-none { background: #eee; color: #555; }
figure { margin: 18px 0 28px; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 13px; color: #333; max-width: 1000px; }
"""

# Sets data-images on <body> once the page has loaded: "all" when every <img> decoded, else
# the missing sources (tests/studies/screenshot_report.sh reads it with --dump-dom).
IMAGE_CHECK = """
window.addEventListener('load', function () {
  var missing = Array.prototype.filter.call(document.images, function (i) {
    return !(i.complete && i.naturalWidth > 0);
  });
  document.body.setAttribute('data-images', missing.length === 0 ? 'all' :
    'missing: ' + missing.map(function (i) { return i.getAttribute('src'); }).join(' '));
});
"""


def verdict_class(verdict):
    if verdict == "reproduced":
        return "v-ok"
    if verdict.startswith("differs"):
        return "v-differs"
    if verdict.startswith("case failed"):
        return "v-failed"
    return "v-none"


def case_rows(cases):
    return [[c.name, c.status, c.outcome, c.sim_s, c.wall_s] for c in cases]


def csv_value(v):
    """Full precision in the CSV files (repr round-trips); empty where there is no value."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return repr(float(v)) if isinstance(v, float) else v


def shown(v):
    """A cell as the page shows it: floats to four significant digits, '–' where there is no value."""
    return fmt(v, 4) if v is None or isinstance(v, float) else v


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows([csv_value(v) for v in row] for row in rows)


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def _cell(value):
    value = shown(value)
    text = html.escape(str(value))
    return f'<td class="num">{text}</td>' if _is_number(str(value)) else f"<td>{text}</td>"


def _table_html(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(_cell(v) for v in row) + "</tr>\n" for row in rows)
    return f"<table><tr>{head}</tr>\n{body}</table>"


def _comparison_html(rows):
    head = "".join(f"<th>{h}</th>" for h in HEADER)
    body = []
    for r in rows:
        crit = f'<div class="crit">judged by: {html.escape(r.criterion)}</div>' if r.criterion else ""
        body.append(f"<tr><td>{html.escape(r.quantity)}{crit}</td><td>{html.escape(r.paper)}</td>"
                    f"<td>{html.escape(r.flightsim)}</td><td>{html.escape(r.deviation)}</td>"
                    f'<td class="{verdict_class(r.verdict)}">{html.escape(r.verdict)}</td></tr>')
    return f"<table><tr>{head}</tr>\n" + "\n".join(body) + "</table>"


def _counts(rows):
    reproduced = sum(r.verdict == "reproduced" for r in rows)
    differs = sum(r.verdict.startswith("differs") for r in rows)
    return f"{reproduced} reproduced, {differs} differ, {len(rows) - reproduced - differs} without a verdict, of {len(rows)}"


RULES = (f"Numbers are reproduced when flightsim lies within {pv.RELATIVE_TOLERANCE:.0%} of the paper's value "
         "(relative to it); qualitative outcomes are judged by the criterion written under each quantity. "
         "A row needing a case that failed or was not run says so instead of a verdict. "
         "Paper values: studies/report/paper_values.py.")


def write(report, cases, out_dir, meta):
    """Write tables/*.csv, index.html and summary.md of one study into out_dir."""
    tables = [ReportTable("paper_vs_flightsim", "Paper vs flightsim", HEADER, [r.cells() for r in report.rows]),
              ReportTable("cases", "Cases", CASE_HEADER, case_rows(cases))] + report.tables
    for t in tables:
        write_csv(out_dir / "tables" / f"{t.slug}.csv", t.header, t.rows)
    meta_text = " · ".join(f"{k}: {v}" for k, v in meta.items() if v)

    parts = [f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
             f"<title>{html.escape(report.title)}</title><style>{CSS}</style></head><body>",
             f"<h1>{html.escape(report.title)}</h1>",
             f'<p class="meta">Paper: {html.escape(report.paper)}<br>{html.escape(meta_text)}</p>',
             f"<h2>Paper vs flightsim</h2><p class=\"note\">{html.escape(_counts(report.rows))}. "
             f"{html.escape(RULES)} (<a href=\"tables/paper_vs_flightsim.csv\">CSV</a>)</p>",
             _comparison_html(report.rows),
             '<h2>Cases</h2><p class="note"><a href="tables/cases.csv">CSV</a></p>',
             _table_html(CASE_HEADER, case_rows(cases))]
    for note in report.notes:
        parts.append(f'<p class="note">{html.escape(note)}</p>')
    parts.append("<h2>Tables</h2>")
    for t in report.tables:
        parts.append(f"<h3>{html.escape(t.title)}</h3><p class=\"note\">{html.escape(t.note)} "
                     f"(<a href=\"tables/{t.slug}.csv\">CSV</a>)</p>")
        parts.append(_table_html(t.header, t.rows))
    parts.append("<h2>Figures</h2>")
    for f in report.figures:
        parts.append(f'<figure><img src="figures/{html.escape(f.file)}" alt="{html.escape(f.file)}">'
                     f"<figcaption>{html.escape(f.caption)}</figcaption></figure>")
    parts.append(f"<script>{IMAGE_CHECK}</script></body></html>\n")
    (out_dir / "index.html").write_text("\n".join(parts))

    md = [f"# {report.title}", "", f"Paper: {report.paper}", "", meta_text, "", "## Paper vs flightsim", "",
          f"{_counts(report.rows)}. {RULES}", "", _markdown(HEADER, [r.cells() for r in report.rows]), "",
          "## Cases", "", _markdown(CASE_HEADER, case_rows(cases)), "", "## Tables", ""]
    md += [f"- [{t.title}](tables/{t.slug}.csv)" for t in report.tables]
    md += ["", "## Figures", ""]
    md += [f"- [{f.file}](figures/{f.file}): {f.caption}" for f in report.figures]
    (out_dir / "summary.md").write_text("\n".join(md) + "\n")


def _markdown(header, rows):
    def esc(v):
        return str(v).replace("|", "\\|").replace("\n", " ")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(esc(shown(v)) for v in row) + " |" for row in rows]
    return "\n".join(lines)
