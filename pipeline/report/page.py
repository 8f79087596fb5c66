"""The frame of every report page: a table of contents, the sections, the folder's files.

A page is a list of `Section` (an anchor, a heading, the body's HTML); `page_html` puts a table of
contents with a link to each section's anchor on top and a section that links every file of the
folder (relative links, so the folder can move with its page). The page is self-contained: figures
are embedded, and the one script an interactive figure needs (plotly.js) is embedded once, in the
head, only when the page has one. The CSS keeps the page within the screen's width down to a
phone's (tables and wide figures scroll inside their box, long paths wrap).
"""

from __future__ import annotations

import html
import os
import re
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote

STYLE = """
*{box-sizing:border-box}
html{-webkit-text-size-adjust:100%}
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:0;background:#f6f7f9;color:#222;
line-height:1.45;overflow-wrap:anywhere}
header{background:#1f2d3d;color:#fff;padding:18px 32px}
header h1{margin:0;font-size:22px} header p{margin:4px 0 0;color:#c9d3de}
main{max-width:1180px;margin:0 auto;padding:12px 24px 48px}
nav.toc{background:#fff;border-radius:8px;box-shadow:0 1px 3px rgba(0,0,0,.08);margin:18px 0;padding:10px 22px}
nav.toc h2{border:0;margin:4px 0}
nav.toc ol{margin:0;padding-left:22px;columns:2 260px}
section{background:#fff;border-radius:8px;box-shadow:0 1px 3px rgba(0,0,0,.08);margin:18px 0;padding:16px 22px;
scroll-margin-top:8px}
h2{font-size:18px;margin:4px 0 12px;border-bottom:1px solid #e3e6ea;padding-bottom:6px}
a.top{float:right;font-size:12px;color:#667;margin-top:6px}
table{border-collapse:collapse;font-size:14px;margin:8px 0;display:block;overflow-x:auto;max-width:100%}
th,td{border-bottom:1px solid #e3e6ea;padding:5px 10px;text-align:right;overflow-wrap:normal}
th:first-child,td:first-child{text-align:left}
.ok{color:#18794e;font-weight:600}.bad{color:#b42318;font-weight:600}
.figs{display:flex;flex-wrap:wrap;gap:10px}.figs figure{margin:0;flex:1 1 min(520px,100%);min-width:0}
.figs figure.wide{flex-basis:100%}
img{max-width:100%;height:auto;border:1px solid #e3e6ea;border-radius:4px}
figcaption{font-size:12px;color:#555;margin-top:2px}
.plot{width:100%;min-width:0;overflow:hidden;margin:8px 0}.plot-title{font-weight:600;font-size:14px;margin:4px 0}
.kpis{display:flex;flex-wrap:wrap;gap:12px}.kpi{background:#f0f3f7;border-radius:6px;padding:8px 14px}
.kpi b{display:block;font-size:20px}.note{color:#666;font-size:13px}
ul.files{list-style:none;padding-left:0;margin:4px 0;font-size:14px}
ul.files li{padding:2px 0}ul.files span{color:#777;font-size:12px;margin-left:6px}
details{margin:6px 0}summary{cursor:pointer;font-weight:600}
code{font-size:13px}
@media (max-width:640px){header{padding:12px 14px}main{padding:6px 8px 32px}section,nav.toc{padding:10px 12px}
th,td{padding:4px 6px;font-size:13px}}
"""
FILES_LISTED_MAX = 5000  # a batch of thousands of jobs: the page lists this many files, and says how many more


@dataclass(frozen=True)
class Section:
    """One section of a page: `anchor` (the id the table of contents links to), `title`, `body` (HTML)."""

    anchor: str
    title: str
    body: str


def anchor_of(title: str) -> str:
    """An id for a heading: ``"Results against the paper"`` -> ``results-against-the-paper``."""
    return re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-") or "section"


def section(title: str, body: str, anchor: str | None = None) -> Section:
    return Section(anchor or anchor_of(title), title, body)


def page_html(title: str, subtitle: str, sections: list[Section], folder: Path) -> str:
    """The whole page: head (styles, plotly.js once if a section has an interactive figure),
    header, table of contents, sections and the folder's files (the last section)."""
    from evtorque.pipeline.report.interactive import plotly_script

    sections = [s for s in sections if s.body] + [section("Files", files_list(folder))]
    script = plotly_script() if any("Plotly.newPlot(" in s.body for s in sections) else ""
    seen: set[str] = set()
    unique = []
    for s in sections:  # two sections of one title (two datasets' figures) get ids of their own
        anchor, k = s.anchor, 2
        while anchor in seen:
            anchor, k = f"{s.anchor}-{k}", k + 1
        seen.add(anchor)
        unique.append(Section(anchor, s.title, s.body))
    toc = "".join(f"<li><a href='#{a}'>{html.escape(t)}</a></li>" for a, t, _ in
                  ((s.anchor, s.title, s.body) for s in unique))
    body = "".join(f"<section id='{s.anchor}'><a class='top' href='#contents'>contents</a>"
                   f"<h2>{html.escape(s.title)}</h2>{s.body}</section>" for s in unique)
    return ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
            "<meta name='viewport' content='width=device-width,initial-scale=1'>"
            f"<title>{html.escape(title)}</title><style>{STYLE}</style>{script}</head><body><header>"
            f"<h1>{html.escape(title)}</h1><p>{subtitle}</p></header><main><nav class='toc' id='contents'>"
            f"<h2>Contents</h2><ol>{toc}</ol></nav>{body}</main></body></html>")


def href(rel: str) -> str:
    """A relative link to the file `rel` (``/`` separators) of the folder, percent-encoded."""
    return html.escape(quote(rel, safe="/=-_.~"), quote=True)


def file_link(folder: Path, rel: str, text: str | None = None) -> str:
    """A link to `rel` in `folder` if it is there, else the name as text."""
    label = html.escape(text or rel)
    return f"<a href='{href(rel)}'>{label}</a>" if (folder / rel).is_file() else label


def output_files(folder: Path) -> list[str]:
    """Every file of `folder` (relative, ``/`` separators, sorted), without hidden files or folders
    (a run's working folders) and the page itself; links to folders are not followed."""
    found = []
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        rel_root = Path(root).relative_to(folder)
        for name in sorted(files):
            rel = (rel_root / name).as_posix()
            if name.startswith(".") or rel == "report.html" or not (Path(root) / name).is_file():
                continue
            found.append(rel)
    return found


def _size(n: int) -> str:
    for unit in ("B", "kB", "MB", "GB"):
        if n < 1000 or unit == "GB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1000
    return ""


def files_list(folder: Path) -> str:
    """The folder's files as relative links, grouped by their top-level folder."""
    files = output_files(folder)
    shown, rest = files[:FILES_LISTED_MAX], len(files) - FILES_LISTED_MAX
    groups: dict[str, list[str]] = {}
    for rel in shown:
        groups.setdefault(rel.split("/", 1)[0] if "/" in rel else "", []).append(rel)

    def items(rels):
        return "".join(f"<li><a href='{href(r)}'>{html.escape(r)}</a><span>{_size((folder / r).stat().st_size)}"
                       "</span></li>" for r in rels)

    parts = [f"<p>{len(files)} files in this folder (links relative to this page).</p>"]
    if "" in groups:
        parts.append(f"<ul class='files'>{items(groups.pop(''))}</ul>")
    for name, rels in groups.items():
        parts.append(f"<details{' open' if len(rels) <= 40 else ''}><summary>{html.escape(name)}/ "
                     f"({len(rels)} files)</summary><ul class='files'>{items(rels)}</ul></details>")
    if rest > 0:
        parts.append(f"<p class='note'>… and {rest} more files, not listed.</p>")
    return "".join(parts)


def write_page(folder: Path, page: str) -> Path:
    """Write `folder`/report.html through a temporary name (nothing half-written is left)."""
    out = folder / "report.html"
    tmp = folder / ".report.html.tmp"  # a fixed name: a report killed outright leaves it for the next to replace
    try:
        tmp.write_text(page, encoding="utf-8")
        tmp.replace(out)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return out
