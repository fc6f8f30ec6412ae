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

html_theme = "alabaster"
html_title = "uavmap"
html_static_path: list[str] = []
html_theme_options = {"nosidebar": False, "page_width": "1200px", "body_max_width": "none"}
