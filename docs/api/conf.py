"""Sphinx configuration of the API reference (``python -m sphinx -W -b html docs/api OUT``;
tests/api/test_api_reference.py builds it with warnings as errors)."""

project = "geardyn"
author = "the geardyn authors"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon"]
autodoc_member_order = "bysource"
autodoc_typehints = "description"
html_theme = "alabaster"
exclude_patterns = ["_build"]
