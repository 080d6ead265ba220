"""The text catalog: every word that rotkin itself puts in front of a student, in English
and in Japanese (the set's two editions).

A notebook chooses its language once, in its first cell: ``rotkin.use_language("en")`` in
the English edition, ``rotkin.use_language("ja")`` in the Japanese one (``notebooks/ja/``),
so the two editions' code cells differ only in that string. From then on the figures' titles,
axis labels and legends (:mod:`rotkin.figures`, :mod:`rotkin.topview`) and the exercise
verdicts (:mod:`rotkin.checks`) come out in that language. Japanese follows the note's own
terms (静止座標系, 回転座標, 角速度, コリオリの加速度, ...).

Each module keeps the entries it uses next to its code and hands them to :func:`register`;
:func:`say` looks one up. Japanese figures need a Japanese font: ``use_language("ja")``
registers IPAex Gothic from the pinned ``matplotlib-fontja`` package (no system font is
needed), with DejaVu Sans behind it for the glyphs IPAex lacks.

This module imports neither matplotlib nor anything else outside the standard library until
a language with its own font is chosen.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from types import MappingProxyType

from ._inputs import choice, instance_of, refuse

__all__ = ["LANGUAGES", "use_language", "language", "say", "register", "entries"]

#: the editions: English and Japanese
LANGUAGES = ("en", "ja")

_state = {"language": "en"}
_catalog: dict[str, dict[str, str]] = {}

#: the font families used for figures in each language (matplotlib tries them in order,
#: glyph by glyph)
FONT_FAMILIES = {"en": ["sans-serif"], "ja": ["IPAexGothic", "DejaVu Sans"]}


def use_language(lang: str) -> None:
    """Choose the language of everything rotkin writes from now on: ``"en"`` or ``"ja"``.

    Parameters
    ----------
    lang : str
        ``"en"`` (English) or ``"ja"`` (Japanese, in the note's terms).

    It returns nothing, so a notebook's first cell shows no output for it in either
    edition.

    Raises
    ------
    ValueError
        If ``lang`` is not one of :data:`LANGUAGES`.

    Examples
    --------
    >>> use_language("ja")
    >>> say("fixed axes")
    '静止座標系の軸'
    >>> use_language("en")
    """
    lang = choice("use_language", "lang", lang, LANGUAGES)
    _state["language"] = lang
    _use_fonts(lang)


def language() -> str:
    """The language in use (``"en"`` until :func:`use_language` says otherwise).

    >>> language()
    'en'
    """
    return _state["language"]


class _RegularIPAex(logging.Filter):
    """IPAex Gothic has no bold face: for a bold text (draw_frame's i, j, k) matplotlib draws
    the regular one and says so on its logger, which a notebook would store as an error
    output. Only that message is dropped."""

    def filter(self, record: logging.LogRecord) -> bool:
        message = record.getMessage()
        return not (
            message.startswith("findfont: Failed to find font weight") and "IPAex" in message
        )


def _use_fonts(lang: str) -> None:
    try:
        import matplotlib
        from matplotlib import font_manager
    except ImportError:  # the numeric core without figures: nothing to draw, nothing to set
        return
    if lang == "ja":
        from matplotlib_fontja import get_font_ttf_path

        log = logging.getLogger("matplotlib.font_manager")
        if not any(isinstance(f, _RegularIPAex) for f in log.filters):
            log.addFilter(_RegularIPAex())
        path = get_font_ttf_path()
        if path not in {f.fname for f in font_manager.fontManager.ttflist}:
            font_manager.fontManager.addfont(path)
    matplotlib.rcParams["font.family"] = FONT_FAMILIES[lang]


def register(entries: Mapping[str, Mapping[str, str]]) -> None:
    """Add catalog entries: ``{key: {"en": ..., "ja": ...}}``, both languages required.

    A key may be registered again only with the same texts (modules can be reloaded).

    >>> register({"example": {"en": "turn rate {rate} deg/s", "ja": "角速度 {rate} °/s"}})
    >>> say("example", rate=5)
    'turn rate 5 deg/s'
    """
    instance_of("register", "entries", entries, Mapping, "a mapping of key to its texts")
    for key, texts in entries.items():
        instance_of(
            "register", f"entries[{key!r}]", texts, Mapping, 'a mapping {"en": ..., "ja": ...}'
        )
        missing = [lang for lang in LANGUAGES if not isinstance(texts.get(lang), str)]
        if missing:
            raise refuse("register", f"entries[{key!r}]", f"has no text for {', '.join(missing)}")
        known = _catalog.get(key)
        if known is not None and known != dict(texts):
            raise refuse("register", f"entries[{key!r}]", "is already registered with other texts")
        _catalog[key] = {lang: texts[lang] for lang in LANGUAGES}


def entries() -> Mapping[str, Mapping[str, str]]:
    """Every entry registered so far, read-only: ``{key: {"en": ..., "ja": ...}}`` (for the
    tests that check each entry has both texts with the same places).

    >>> entries()["fixed axes"]["ja"]
    '静止座標系の軸'
    """
    return MappingProxyType({key: MappingProxyType(texts) for key, texts in _catalog.items()})


def say(key: str, **fields) -> str:
    """The catalog's text for ``key`` in the language in use, with ``fields`` filled in.

    Parameters
    ----------
    key : str
        The entry's key (its English text, or a short name).
    **fields
        Values for the ``{name}`` places in the text.

    Returns
    -------
    str

    Raises
    ------
    KeyError
        If no module registered ``key`` (a fault of rotkin, not of its caller).

    Examples
    --------
    >>> say("fixed axes")
    'fixed axes'
    """
    try:
        texts = _catalog[key]
    except KeyError:
        raise KeyError(f"say: no catalog entry {key!r} (rotkin's own fault)") from None
    return texts[_state["language"]].format(**fields)


register(
    {
        "fixed axes": {"en": "fixed axes", "ja": "静止座標系の軸"},
    }
)
