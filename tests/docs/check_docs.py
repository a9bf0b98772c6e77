#!/usr/bin/env python3
"""Every style registered in src/USER-FLUIDBED has a doc page doc/<kind>_<name>.rst with the LAMMPS
sections (Syntax, Examples, Description, Restart info, Restrictions, Related commands, Default), is
listed in the package page and in README.md's style table, and is used in at least one example or
test deck."""
import glob
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(repo, "tests", "lib"))
from fluidbed_testlib import Checks, registered_styles  # noqa: E402

SECTIONS = ["Syntax", "Examples", "Description", "Restart info", "Restrictions", "Related commands", "Default"]
checks = Checks("docs")
readme = open(os.path.join(repo, "README.md")).read()
pkg_page = open(os.path.join(repo, "doc", "Package_USER-FLUIDBED.rst")).read()
decks = ""
for pat in ("examples/*/in.*", "tests/decks/*/in.*", "tests/decks/*/check.py"):
    for f in glob.glob(os.path.join(repo, pat)):
        decks += open(f).read()

styles = registered_styles(os.path.join(repo, "src", "USER-FLUIDBED"))
checks.true(len(styles) > 0, "styles found")
for kind, name in styles:
    page = "%s_%s" % (kind, name.replace("/", "_"))
    path = os.path.join(repo, "doc", page + ".rst")
    if not checks.true(os.path.exists(path), "doc page %s.rst exists" % page):
        continue
    text = open(path).read()
    title = "%s %s command" % (kind, name)
    checks.true(title in text, "%s: title '%s'" % (page, title))
    pos = -1
    for sec in SECTIONS:
        m = re.search(r"^%s\n[\"=\-~^]{3,}\s*$" % re.escape(sec), text, re.M)
        checks.true(m is not None and m.start() > pos, "%s: section '%s' present and in order" % (page, sec))
        if m:
            pos = m.start()
    checks.true("`%s %s`" % (kind, name) in readme, "README.md style table lists %s %s" % (kind, name))
    checks.true("<%s>" % page in pkg_page, "package page links %s" % page)
    checks.true(name in decks, "%s %s is used in an example or test deck" % (kind, name))
sys.exit(checks.report())
