"""Sphinx configuration of uavmap's documentation site (``sphinx-build -W -b html docs OUT``).

Builds offline: no intersphinx, no remote images. Markdown pages are read by MyST, the API reference
is autodoc over the numpy-style docstrings (napoleon), and ``-b doctest`` runs the docstring examples.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

project = "uavmap"
author = "the uavmap developers"
copyright = "2026, the uavmap developers"
release = "0.1.0"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.doctest",
]

source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
# docs/results/ holds campaign outputs (tables, CSV, figures) the pages link to; they are not pages.
exclude_patterns = ["_build", "results/**", "Thumbs.db", ".DS_Store"]

myst_heading_anchors = 4
myst_enable_extensions = ["colon_fence", "deflist"]

autodoc_default_options = {"members": True, "show-inheritance": True, "ignore-module-all": True}
autodoc_member_order = "bysource"
autodoc_typehints = "none"
autodoc_mock_imports: list[str] = []
napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_rtype = False
napoleon_use_ivar = True  # "Attributes" as fields of their class, not objects a property would duplicate

html_theme = "alabaster"
html_title = "uavmap"
html_static_path: list[str] = []
html_theme_options = {"nosidebar": False, "page_width": "1200px", "body_max_width": "none"}


def _glossary_directive():  # type: ignore[no-untyped-def]
    """``{uavmap-glossary}``: the glossary of :mod:`uavmap.glossary` as a Sphinx glossary.

    The report (``report.html``) prints the same list, so the page and the report cannot differ.
    """
    from docutils.statemachine import StringList
    from sphinx.util.docutils import SphinxDirective

    from uavmap.glossary import GLOSSARY

    class GlossaryDirective(SphinxDirective):
        has_content = False

        def run(self):  # type: ignore[no-untyped-def]
            lines = ["```{glossary}"]  # the page is Markdown: MyST parses what is nested here
            for term, text in GLOSSARY:
                lines += [term, f"   {text}", ""]
            lines += ["```"]
            from docutils import nodes

            node = nodes.section()
            node.document = self.state.document
            self.state.nested_parse(StringList(lines, source="uavmap.glossary"), self.content_offset, node)
            return node.children

    return GlossaryDirective


def setup(app):  # type: ignore[no-untyped-def]
    """Register the ``uavmap-glossary`` directive."""
    app.add_directive("uavmap-glossary", _glossary_directive())
    return {"parallel_read_safe": True}
