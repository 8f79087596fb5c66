"""What every report.html must be, checked on the page as written: a table of contents whose
anchors exist, a relative link to every file of its folder and to nothing that is not there,
nothing loaded from the network, plotly.js at most once; and the data of its interactive figures
read back from the page (plotly's base64 typed arrays)."""

from __future__ import annotations

import base64
import json
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import numpy as np

from evtorque.pipeline.report.page import output_files


class _Tags(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids, self.hrefs, self.srcs, self.toc, self.links, self.scripts_with_src = set(), [], [], [], [], []
        self._in_toc = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "nav":
            self._in_toc += a.get("id") == "contents"
        if tag == "a" and "href" in a:
            self.hrefs.append(a["href"])
            if self._in_toc:
                self.toc.append(a["href"])
        if "src" in a:
            self.srcs.append(a["src"])
            if tag == "script":
                self.scripts_with_src.append(a["src"])
        if tag == "link":
            self.links.append(a)

    def handle_endtag(self, tag):
        if tag == "nav" and self._in_toc:
            self._in_toc -= 1


def check_page(folder: Path) -> str:
    """The page of `folder`, after the checks every page must pass."""
    page = (folder / "report.html").read_text(encoding="utf-8")
    tags = _Tags()
    tags.feed(page)
    # a table of contents, each entry an anchor on the page
    assert len(tags.toc) >= 2 and all(h.startswith("#") for h in tags.toc), tags.toc
    missing = [h for h in tags.toc if h[1:] not in tags.ids]
    assert not missing, f"table of contents: no anchor for {missing}"
    # links: in-page anchors that exist, or relative links to files of the folder that exist
    linked = set()
    for h in tags.hrefs:
        if h.startswith("#"):
            assert h[1:] in tags.ids, f"link {h}: no such anchor"
            continue
        parts = urlsplit(h)
        assert not parts.scheme and not parts.netloc and not h.startswith("/"), f"link {h}: not relative"
        rel = unquote(parts.path)
        assert (folder / rel).is_file(), f"link {h}: no file {folder / rel}"
        linked.add(rel)
    unlinked = set(output_files(folder)) - linked
    assert not unlinked, f"files of the folder without a link: {sorted(unlinked)[:5]}"
    # offline: no script, style sheet or image from elsewhere (images are data: URLs)
    assert not tags.scripts_with_src and not tags.links, "the page loads a script or a style sheet"
    assert all(s.startswith("data:image/png;base64,") for s in tags.srcs), [s[:40] for s in tags.srcs]
    assert not re.search(r"@import|url\(\s*['\"]?(https?:)?//", page.split("</style>", 1)[0])
    # plotly.js once, and only on a page with a plot
    bundles = page.count("* plotly.js v")
    plots = page.count("Plotly.newPlot(")
    assert bundles == (1 if plots else 0), (bundles, plots)
    return page


def plot_traces(page: str, div_id: str) -> list[dict]:
    """The traces of the interactive figure `div_id`, their typed arrays decoded to numpy arrays."""
    found = re.search(r'Plotly\.newPlot\(\s*"' + re.escape(div_id) + r'",\s*', page)
    assert found, f"no interactive figure {div_id}"
    start = found.end()
    traces, _ = json.JSONDecoder().raw_decode(page[start:])

    def decode(value):
        if isinstance(value, dict) and "bdata" in value:
            return np.frombuffer(base64.b64decode(value["bdata"]), dtype=np.dtype(value["dtype"]))
        if isinstance(value, list):
            return np.asarray(value)
        return value

    return [{k: decode(v) for k, v in trace.items()} for trace in traces]


def plot_ids(page: str) -> list[str]:
    return re.findall(r'Plotly\.newPlot\(\s*"([^"]+)"', page)
