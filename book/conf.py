"""Sphinx configuration of the book, one edition per build (book/build.py sets BOOK_EDITION).

The notebooks are read with their stored outputs and never executed. book/_ext/rotkin_book.py
folds the speaker notes, names the command that runs each notebook, gives each figure alt
text, and keeps LaTeX out of the browser's tab titles.
"""

import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

edition = os.environ.get("BOOK_EDITION", "en")

project = "回転のキネマティクス" if edition == "ja" else "Rotation kinematics"
html_title = (
    "回転のキネマティクス：導き、計算機で確かめる"
    if edition == "ja"
    else "Rotation kinematics, derived and checked"
)
author = ""
copyright = ""
language = edition
extensions = ["myst_nb", "sphinx-mathjax-offline", "rotkin_book"]

# the stored outputs are complete and deterministic: show them, never run a cell
nb_execution_mode = "off"
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath", "html_image"]
myst_dmath_double_inline = True
# the notebooks' own headings carry "01 · …"; number nothing more
myst_heading_anchors = 3
suppress_warnings = ["myst.header", "mystnb.unknown_mime_type", "misc.highlighting_failure"]

# Sphinx's Japanese splitter finds nothing for 座標変換; the English one indexes the
# Japanese runs as words and finds them (measured in issue 25)
html_search_language = "en"

html_theme = "sphinx_book_theme"
html_static_path = ["_static"]
html_css_files = ["rotkin_book.css"]
html_copy_source = True
# the download button then offers the notebook itself, not a .txt copy of it
html_sourcelink_suffix = ""
html_last_updated_fmt = None
html_theme_options = {
    "use_download_button": True,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "show_toc_level": 2,
    "navigation_with_keys": False,
}
exclude_patterns = ["_build", "**.ipynb_checkpoints"]

# the fold of a cell tagged hide-input, in the edition's language
if edition == "ja":
    nb_code_prompt_show = "コードを表示"
    nb_code_prompt_hide = "コードを隠す"
