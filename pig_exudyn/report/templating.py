"""The one Jinja environment of the package: every text output (Markdown, HTML) is rendered here.

Templates are package data (``report/templates``); HTML templates are autoescaped by extension,
Markdown ones are not. Every filter a template uses is registered here, so a template renders the
same whichever module asks for it. jinja2 is imported only when a page is rendered.
"""

from __future__ import annotations

import re
from typing import Any

from pig_exudyn.results.formatting import format_frequency, format_percent, format_value

__all__ = ["environment", "escape", "render", "safe_url"]

#: the URL schemes a page may link or load (a URL without a scheme is relative: allowed)
SAFE_SCHEMES = ("http", "https")
_SCHEME = re.compile(r"^([A-Za-z][A-Za-z0-9+.-]*):")
_IGNORED_IN_URLS = re.compile(r"[\x00-\x20\x7f]")  # a browser drops these inside a scheme ("java\tscript:")


def escape(text: Any) -> str:
    """Escape ``text`` for HTML text and attribute values, as the templates' autoescaping does.

    Parameters
    ----------
    text : any
        The text (converted with ``str``).

    Returns
    -------
    str
        ``&``, ``<``, ``>``, ``"`` and ``'`` as entities (MarkupSafe, Jinja's own escaping).
    """
    from markupsafe import escape as markup_escape

    return str(markup_escape(str(text)))


def safe_url(url: str) -> str | None:
    """Return ``url`` if a page may link or load it: relative, ``http`` or ``https``; else None.

    Parameters
    ----------
    url : str
        The URL as written (not yet escaped).

    Returns
    -------
    str or None
        ``url`` itself, or None for any other scheme (``javascript:``, ``data:``, ``vbscript:``,
        ``file:``), however it is spelled (case, entities, control characters).
    """
    import html

    scheme = _SCHEME.match(_IGNORED_IN_URLS.sub("", html.unescape(url)))
    return url if scheme is None or scheme.group(1).lower() in SAFE_SCHEMES else None


def _markdown_cell(value: Any) -> str:
    """A table cell of a Markdown table: formatted, with pipes escaped and on one line."""
    return format_value(value).replace("|", "\\|").replace("\n", " ")


def environment(*, keep_trailing_newline: bool = False):
    """The Jinja environment of the package templates, with every filter they use.

    Parameters
    ----------
    keep_trailing_newline : bool
        Keep a template's final newline: the stand-alone Markdown files (``modes.md``,
        ``calibration.md``, ``modes_animation.md``) end with one, the HTML pages do not.
    """
    import jinja2

    from pig_exudyn.report.compact_tables import compact_cell_class, text_columns
    from pig_exudyn.report.tables import cell_class, cell_tip

    env = jinja2.Environment(
        loader=jinja2.PackageLoader("pig_exudyn.report", "templates"),
        autoescape=jinja2.select_autoescape(["html", "html.j2"]),
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=keep_trailing_newline,
        undefined=jinja2.StrictUndefined,
    )
    env.filters.update(
        fmt=format_value,
        md=_markdown_cell,
        cell_class=cell_class,
        compact_class=compact_cell_class,
        text_columns=text_columns,
        cell_tip=cell_tip,
        kb=lambda size: f"{size / 1024:.0f} kB",
        hz=format_frequency,
        percent=format_percent,
    )
    return env


def render(template: str, *, keep_trailing_newline: bool = False, **context: Any) -> str:
    """Render package template ``template`` with ``context`` (see :func:`environment`).

    Parameters
    ----------
    template : str
        The template's file name among the package templates.
    keep_trailing_newline : bool
        Keep the template's final newline.
    **context : any
        The template's variables.

    Returns
    -------
    str
        The rendered text.
    """
    return environment(keep_trailing_newline=keep_trailing_newline).get_template(template).render(**context)
