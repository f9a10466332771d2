"""Sphinx configuration of the discon_py documentation (``make docs``; CI builds it with -W -n).

Why Sphinx (and not MkDocs): ROSCO's and OpenFAST's users read Sphinx sites on Read the Docs, so the
layout and the search are what they know; autodoc imports the package and documents the Numba-compiled
code from its Python docstrings (the per-step functions keep theirs); sphinx-argparse renders the CLI
reference from the very parser ``discon-py`` runs; MyST lets every page, including the generated ones,
be Markdown that also reads on GitHub.
"""
from __future__ import annotations

import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS.parent / "src"))

from discon_py import __version__, reference_pages  # noqa: E402

# the generated reference pages (parameters, avrSWAP records, errors) are rewritten from the code first
reference_pages.write_pages(DOCS)

project = "discon_py"
author = "the discon_py developers"
copyright = "the discon_py developers, Apache-2.0"
release = version = __version__

extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinxarg.ext"]
source_suffix = {".md": "markdown"}
root_doc = "index"
# pages included by results/validation.md and results/study.md, not pages of their own
exclude_patterns = ["_build", "validation_iea15mw.md", "validation_iea15mw_identified.md", "results/study_usflowt/*.md", "results/dlc_iea15mw/*.md",
                    "results/dlc_iea15mw_compensation/*.md", "results/dlc_iea15mw_fresh/*.md"]
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# broken internal references are errors (with -W): every page link, heading anchor, :doc: and :ref:
# target.  Python-domain roles in docstrings may name objects the curated API page does not document
# (a private helper, numpy's types): they render as code, and are not checked
nitpicky = True
nitpick_ignore_regex = [(r"py:.*", r".*")]

autodoc_member_order = "bysource"
autodoc_typehints = "description"
napoleon_google_docstring = True
napoleon_numpy_docstring = True

html_theme = "alabaster"
html_title = f"discon_py {version}"
html_static_path: list[str] = []
