#!/usr/bin/env python3
"""Render the evidence report in Debian's headless chromium and check what a
reader would see.

Usage: render_check.py [--pdf OUT.pdf] INDEX.html

Fails (exit 1, one line per finding) on
  - raw Markdown table text in the rendered page (`| a | b |`, `|---|`):
    pandoc left a table it could not parse as a paragraph;
  - an <img> that did not load in the browser (naturalWidth 0), or whose
    file is missing, empty or neither a PNG nor an SVG;
  - a <figure> without a non-empty <figcaption>.
Exit 2 when chromium itself could not be run.

The page is not modified: a copy with a <base> pointing at the report's
directory and a small script is rendered from a temporary directory. The
script waits for the load event (all images decoded or failed), then writes
what it saw as JSON into the DOM that --dump-dom prints.
"""
import argparse
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse

# Runs after every image has loaded or failed. <pre> is hidden first so that
# a table quoted in a code block is not taken for a broken one; innerText
# then gives the text as laid out (a rendered table has no pipes in it).
PROBE = r"""
<script>
window.addEventListener("load", function () {
  document.querySelectorAll("pre").forEach(function (p) { p.style.display = "none"; });
  var out = {
    text: document.body.innerText,
    images: Array.from(document.images).map(function (i) {
      return {src: i.getAttribute("src"), url: i.src, width: i.naturalWidth};
    }),
    figures: Array.from(document.querySelectorAll("figure")).map(function (f) {
      var c = f.querySelector("figcaption"), i = f.querySelector("img");
      return {src: i ? i.getAttribute("src") : "", caption: c ? c.innerText.trim() : ""};
    })
  };
  var s = document.createElement("script");
  s.type = "application/json";
  s.id = "render-check";
  s.textContent = JSON.stringify(out).replace(/</g, "\\u003c");
  document.body.appendChild(s);
});
</script>
"""

# Pipe-table text that pandoc did not turn into a table ends up in a
# paragraph, its rows joined by spaces: a delimiter row `|---|` or two cells
# `| a | b |` anywhere in a line. A rendered table's cells are separated by
# tabs in innerText, so each tab-separated piece is tested on its own; only a
# single cell whose own text holds three pipes would be flagged wrongly
# (md_table escapes them; such a cell deserves a look anyway). Pandoc's
# smart punctuation renders a `---` rule row as em dashes, `|—|—|`.
RAW_TABLE = re.compile(r"\|\s*:?[-\u2013\u2014]+:?\s*\||\|[^|]+\|[^|]+\|")


def chromium_args(tmp):
    # as root in a container: no sandbox, no GPU; a throw-away profile so
    # nothing is written to ~/.config and no first-run network traffic
    return ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu",
            "--no-first-run", "--disable-extensions", "--user-data-dir=%s" % tmp]


def render(index, tmp):
    page = index.read_text(encoding="utf-8")
    base = '<base href="%s/">' % index.parent.resolve().as_uri()
    page = re.sub(r"<head[^>]*>", lambda m: m.group(0) + base, page, count=1) \
        if re.search(r"<head[^>]*>", page) else base + page
    page = page.replace("</body>", PROBE + "</body>") if "</body>" in page else page + PROBE
    probe = tmp / "page.html"
    probe.write_text(page, encoding="utf-8")
    r = subprocess.run(chromium_args(tmp / "profile") + ["--virtual-time-budget=10000", "--dump-dom",
                                                          probe.as_uri()],
                       capture_output=True, text=True, timeout=120)
    m = re.search(r'<script type="application/json" id="render-check">(.*?)</script>', r.stdout, re.S)
    if not m:
        raise RuntimeError("chromium (exit %d) did not run the probe:\n%s" % (r.returncode, r.stderr[-2000:]))
    return json.loads(m.group(1))


def md_lines_in(md_lines, text):
    """The lines of evidence.md (table rows) that a rendered piece holds."""
    return [n for n, line in enumerate(md_lines, 1)
            if line.strip().startswith("|") and line.strip() in text]


def image_file_problem(index, src):
    url = urllib.parse.urlparse(src)
    if url.scheme not in ("", "file"):
        return "not a local file (the report must render offline)"
    path = (index.parent / urllib.parse.unquote(url.path)).resolve()
    if not path.is_file():
        return "missing file %s" % path
    head = path.read_bytes()[:512]
    if not head:
        return "empty file %s" % path
    if head.startswith(b"\x89PNG\r\n\x1a\n") or b"<svg" in head:
        return None
    return "%s is neither a PNG nor an SVG" % path


def check(index, seen):
    md = index.with_name("evidence.md")
    md_lines = md.read_text(encoding="utf-8").splitlines() if md.exists() else []
    errors = []
    for line in seen["text"].splitlines():
        for piece in line.split("\t"):
            m = RAW_TABLE.search(piece)
            if not m:
                continue
            ns = md_lines_in(md_lines, piece)
            where = " (%s:%s%s)" % (md.name, ",".join(map(str, ns[:3])),
                                    " and %d more lines" % (len(ns) - 3) if len(ns) > 3 else "") if ns else ""
            errors.append("%s: raw Markdown table text%s: %s" % (index, where, piece[m.start():][:160]))
    for img in seen["images"]:
        why = image_file_problem(index, img["src"])
        if why is None and not img["width"]:
            why = "did not load in chromium"
        if why:
            errors.append("%s: <img src=%r>: %s" % (index, img["src"], why))
    for fig in seen["figures"]:
        if not fig["caption"]:
            errors.append("%s: <figure> of %r has no caption" % (index, fig["src"]))
    return errors


def print_pdf(index, pdf, tmp):
    pdf.parent.mkdir(parents=True, exist_ok=True)
    r = subprocess.run(chromium_args(tmp / "profile-pdf") + ["--no-pdf-header-footer",
                                                              "--print-to-pdf=%s" % pdf.resolve(),
                                                              index.resolve().as_uri()],
                       capture_output=True, text=True, timeout=120)
    ok = pdf.is_file() and pdf.read_bytes()[:5] == b"%PDF-"
    return None if ok else "chromium --print-to-pdf (exit %d) wrote no PDF" % r.returncode


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("index", type=pathlib.Path)
    ap.add_argument("--pdf", type=pathlib.Path, help="also print the page to this PDF")
    args = ap.parse_args(argv)
    if not shutil.which("chromium"):
        print("render-check: chromium not installed (tools/bootstrap.sh)", file=sys.stderr)
        return 2
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="render-check."))
    try:
        try:
            seen = render(args.index, tmp)
        except (RuntimeError, subprocess.TimeoutExpired, ValueError) as exc:
            print("render-check: %s: %s" % (args.index, exc), file=sys.stderr)
            return 2
        errors = check(args.index, seen)
        if args.pdf:
            why = print_pdf(args.index, args.pdf, tmp)
            if why:
                errors.append("%s: %s" % (args.pdf, why))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for e in errors:
        print("render-check: " + e)
    print("render-check: %s: %d image(s), %d figure(s), %d problem(s)%s"
          % (args.index, len(seen["images"]), len(seen["figures"]), len(errors),
             ", PDF %s" % args.pdf if args.pdf and not errors else ""))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
