#!/usr/bin/env python3
"""Exports the SVG panels of one slab of a cmbg teaching report as standalone
.svg files (with the page's style sheet inside each), for docs/img/.

usage: export_svg.py REPORT.html SLAB OUTDIR PREFIX
Writes OUTDIR/PREFIX_<panel>.svg for every panel of <section id="slab-SLAB">,
and OUTDIR/PREFIX_reeb.svg for the Reeb graph.
"""
import os
import re
import sys


def main():
    page, slab, outdir, prefix = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    html = open(page, encoding="utf-8").read()
    style = re.search(r"<style>(.*?)</style>", html, re.S).group(1)
    start = html.index('<section class="slab" id="slab-%s"' % slab)
    section = html[start:html.index("</section>", start)]
    os.makedirs(outdir, exist_ok=True)
    written = []

    def save(name, svg):
        svg = svg.replace(">", "><style>" + style + "</style>", 1)
        path = os.path.join(outdir, "%s_%s.svg" % (prefix, name))
        with open(path, "w", encoding="utf-8") as f:
            f.write(svg + "\n")
        written.append(path)

    for m in re.finditer(r'<svg class="panel ([a-z0-9 ]+)".*?</svg>', section, re.S):
        save(m.group(1).replace(" ", "_"), m.group(0))
    reeb = re.search(r'<svg class="reeb".*?</svg>', html, re.S)
    if reeb:
        save("reeb", reeb.group(0))
    print("\n".join(written))


if __name__ == "__main__":
    main()
