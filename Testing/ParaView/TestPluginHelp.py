#!/usr/bin/env python3
"""The ParaView plugin's help pages (PT_PLUGIN_HELP): built, complete, and in the plugin.

usage: TestPluginHelp.py --qch PLUGIN.qch --plugin PLUGIN.so --xml ProjectedTetrahedra.xml

The .qch is a Qt help file (SQLite; each page zlib-compressed behind a
4-byte length, qCompress). Asserts:
- it has the overview (index.html, saying where the mode is: Select Mapper,
  the gear) and a page for the mapper, the source and the filter;
- the mapper's page holds, for every property the panel shows (not the
  read-only ones, which ParaView's pages leave out), its label and the
  first words of its XML <Documentation>;
- the plugin library embeds that .qch (ParaView registers it with the GUI's
  help on loading the plugin).
Exit status: 0 pass, 1 fail.
"""
import argparse
import base64
import html
import re
import sqlite3
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

FAILURES = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        FAILURES.append(what)


def words(text):
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", text)).split())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--qch", required=True)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--xml", required=True)
    args = parser.parse_args()

    db = sqlite3.connect(args.qch)
    pages = {}
    for name, data in db.execute(
            "SELECT n.Name, d.Data FROM FileNameTable n JOIN FileDataTable d ON n.FileId = d.Id"):
        if not name or not data:
            continue  # the folder's own entry
        (length,) = struct.unpack(">I", data[:4])
        text = zlib.decompress(data[4:]).decode("utf-8")
        check(len(text) == length, "%s decompresses to its stated length" % name)
        pages[name] = words(text)
    print("pages: %s" % sorted(pages))
    for name in ("index.html", "mappers.PTVolumeMapper.html", "sources.BinaryStarSource.html",
                 "filters.PTTetrahedralize.html"):
        check(name in pages, "the help has %s" % name)
    index = pages.get("index.html", "")
    check("Select Mapper" in index and "gear" in index and "Volume Rendering" in index,
          "the overview says where the mode is found (Select Mapper, the gear)")

    page = pages.get("mappers.PTVolumeMapper.html", "")
    root = ET.parse(args.xml).getroot()
    mapper = next(p for p in root.iter("Proxy") if p.get("name") == "PTVolumeMapper")
    shown = 0
    for prop in mapper:
        if not prop.tag.endswith("Property") or prop.get("information_only") == "1" or \
                prop.get("panel_visibility") == "never":
            continue
        doc = prop.find("Documentation")
        first = " ".join((doc.text or "").split()[:8]) if doc is not None else ""
        label = prop.get("label") or prop.get("name")
        check(label in page and first and first in page,
              "the mapper's page has %s and its documentation (%r)" % (label, first))
        shown += 1
    check(shown >= 10, "%d panel properties checked" % shown)

    qch = open(args.qch, "rb").read()
    plugin = open(args.plugin, "rb").read()
    check(base64.b64encode(qch[:3000]).decode()[:76] .encode() in plugin,
          "the plugin embeds the .qch (its base64, as ParaView's ProcessXML writes it)")
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
