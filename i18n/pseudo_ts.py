#!/usr/bin/env python3
"""Writes the pseudo locale: a .ts whose every translation is its source text accented and
about 40 % longer, in brackets ("Start" -> "[Ŝţàŕţ ~]"), so a layout test shows where a longer
language would be cut and a screenshot shows any text that does not go through tr().
Placeholders (%1, %L2, %n), mnemonics (&&, &F), HTML tags and entities stay as they are.

usage: pseudo_ts.py IN.ts OUT.ts   (IN: a .ts with every source text, e.g. kjosim_de.ts)
"""
import re
import sys
import xml.etree.ElementTree as ET

ACCENTS = str.maketrans(
    "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ",
    "àƀçđéƒĝĥíĵķĺɱñöþʠŕŝţüṽŵẋýžÀƁÇĐÉƑĜĤÍĴĶĹṀÑÖÞǪŔŜŢÜṼŴẊÝŽ")
# What must pass unchanged: placeholders, tags, entities, escapes and mnemonics.
KEEP = re.compile(r"%L?\d+|%n|<[^>]*>|&[a-zA-Z#0-9]+;|&&|&(?=\w)|\\n|\n")


def pseudo(text):
    out, pos, letters = [], 0, 0
    for m in KEEP.finditer(text):
        piece = text[pos:m.start()]
        letters += sum(c.isalnum() for c in piece)
        out.append(piece.translate(ACCENTS))
        out.append(m.group(0))
        pos = m.end()
    piece = text[pos:]
    letters += sum(c.isalnum() for c in piece)
    out.append(piece.translate(ACCENTS))
    body = "".join(out)
    if not body.strip():
        return text
    # In words of at most five: one long run would be a word no real language has, and a label
    # that cannot wrap it would widen its page.
    n = max(1, round(0.4 * max(letters, len(text))) - 2)
    pad = " ".join("~" * min(5, n - i) for i in range(0, n, 5))
    return "[" + body + " " + pad + "]"


def main(src, dst):
    tree = ET.parse(src)
    root = tree.getroot()
    root.set("language", "en")  # two plural forms, as the source
    for message in root.iter("message"):
        source = message.findtext("source") or ""
        for t in message.findall("translation"):
            message.remove(t)
        t = ET.SubElement(message, "translation")
        if message.get("numerus") == "yes":
            for _ in range(2):
                ET.SubElement(t, "numerusform").text = pseudo(source)
        else:
            t.text = pseudo(source)
    tree.write(dst, encoding="utf-8", xml_declaration=True)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
