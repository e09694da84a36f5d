"""MkDocs hook of handopt's documentation site (``hooks:`` in ``mkdocs.yml``).

At build time it adds three things to the site that are not files under ``docs/``:

* ``reference/cli.md``: the command-line reference, generated from :func:`handopt.cli.build_parser`
  (every command, its usage, and every option with its help), so it cannot drift from the parser;
* ``results/...``: the figures and tables of the repository's ``results/`` folder, served at the same
  path as in the repository, so the pages show the committed figures without a second copy in git;
* ``notebooks/*.ipynb``: the walkthrough notebooks, rendered by mkdocs-jupyter with their committed
  outputs (not executed at build time).
"""
from __future__ import annotations

import argparse
import html
import re
import sys
from pathlib import Path

from mkdocs.plugins import event_priority
from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:  # the checkout's handopt, also where it is not installed
    sys.path.insert(0, str(ROOT))

# what of results/ the site serves (figures, and the tables and records the pages link to)
RESULT_SUFFIXES = {".png", ".csv", ".json", ".yaml", ".urdf"}
CLI_PAGE = "reference/cli.md"


def _subcommands(parser: argparse.ArgumentParser):
    """(name, help, subparser) of a parser's sub-commands, in the parser's order."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help for a in action._choices_actions}
            for name, sub in action.choices.items():
                yield name, helps.get(name) or "", sub


def commands(parser: argparse.ArgumentParser | None = None, prefix: str = "handopt"):
    """Every command of the ``handopt`` parser as (``"handopt study run"``, help, parser), depth first."""
    if parser is None:
        from handopt.cli import build_parser

        parser = build_parser()
    out = []
    for name, helptext, sub in _subcommands(parser):
        full = f"{prefix} {name}"
        out.append((full, helptext or sub.description or "", sub))
        out.extend(commands(sub, full))
    return out


_MARKDOWN_SPECIAL = re.compile(r"([*_\[\]])")


def _cell(text: str) -> str:
    """Help text for a Markdown table cell, shown as the parser has it: one line, ``<``, ``>`` and ``&``
    escaped, no bare pipes, and the characters Markdown would read as emphasis or a link (``hands/*.yaml``)
    escaped outside the help's own code spans."""
    parts = " ".join(str(text).split()).split("`")
    for i in range(0, len(parts), 2):   # the even parts lie outside `code spans`
        parts[i] = _MARKDOWN_SPECIAL.sub(r"\\\1", html.escape(parts[i], quote=False)).replace("|", "&#124;")
    return "`".join(parts)


def _code(text: str) -> str:
    """A code span for a Markdown table cell (Python-Markdown's tables keep a pipe inside a code span)."""
    return "`" + " ".join(str(text).split()).replace("`", "'") + "`"


def _option_rows(sub: argparse.ArgumentParser):
    formatter = sub._get_formatter()
    rows = []
    for a in sub._actions:
        if isinstance(a, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        if a.option_strings:
            name = ", ".join(_code(s) for s in a.option_strings)
            if a.nargs != 0:
                name += " " + _code(formatter._format_args(a, a.dest.upper()))
        else:
            name = _code(a.metavar or a.dest) + " (positional)"
        helptext = formatter._expand_help(a) if a.help and a.help != argparse.SUPPRESS else ""
        if a.choices and not isinstance(a.choices, dict):
            choices = "one of " + ", ".join(_code(c) for c in a.choices)
        else:
            choices = ""
        text = "; ".join(t for t in (_cell(helptext), choices) if t)
        default = ""
        if a.option_strings and a.nargs != 0 and a.default not in (None, argparse.SUPPRESS):
            default = _code(a.default)
        rows.append(f"| {name} | {text} | {default} |")
    return rows


def cli_markdown() -> str:
    """The command-line reference page."""
    lines = [
        "# Command-line reference",
        "",
        "Generated from the parser (`handopt.cli.build_parser()`) when the site is built: every command,",
        "its usage and every option with its help. `handopt COMMAND -h` prints the same. Lengths are",
        "millimetres and angles degrees at the command line ([Units](../concepts/units.md)); the commands",
        "that score hands take `--manifold FILE` (default: `HANDOPT_MANIFOLD`, else the packaged",
        "manifold), and most that print results take `--json`. `--storage` takes the URLs of",
        "[study storage](../how-to/run-a-study.md#storage).",
        "",
        "| command | what it does |",
        "|---|---|",
    ]
    cmds = commands()
    for full, helptext, sub in cmds:
        anchor = full.replace(" ", "-")
        lines.append(f"| [`{full}`](#{anchor}) | {_cell(helptext)} |")
    lines.append("")
    for full, helptext, sub in cmds:
        depth = full.count(" ")
        anchor = full.replace(" ", "-")
        lines += [f"{'#' * min(depth + 1, 4)} `{full}` {{#{anchor}}}", ""]
        if helptext:
            lines += [_cell(helptext), ""]
        if sub.description and sub.description != helptext:
            lines += [_cell(sub.description), ""]
        usage = sub.format_usage().strip()
        lines += ["```text", usage, "```", ""]
        rows = _option_rows(sub)
        if rows:
            lines += ["| option | help | default |", "|---|---|---|", *rows, ""]
    return "\n".join(lines) + "\n"


# the docstrings' reStructuredText cross-reference roles (:func:`x`, :class:`~a.b.C`): mkdocstrings renders the
# docstrings as Markdown, which shows a role as literal text before the code span
_ROLE = re.compile(r":(?:py:)?(?:class|func|meth|mod|data|attr|exc|obj|const):(?=<code>)")
_TILDE = re.compile(r"<code>~(?:[\w]+\.)*([\w]+)</code>")
_LITERAL_COLONS = re.compile(r"::(?=</p>)")


def on_page_content(html_text: str, page, config, files) -> str:
    """Docstring markup that Markdown does not know, as a reader expects it: ``:func:`x``` shows ``x``,
    ``:class:`~a.b.C``` shows ``C``, and a paragraph ending in a literal-block ``::`` ends in one colon."""
    html_text = _ROLE.sub("", html_text)
    html_text = _TILDE.sub(r"<code>\1</code>", html_text)
    return _LITERAL_COLONS.sub(":", html_text)


def _repository_file(rel: str, config) -> File:
    """A file of the checkout outside ``docs/``, served at its repository path ``rel``.

    A plain ``File`` with the checkout as its source folder (not ``File.generated``): mkdocs-jupyter
    wraps the notebooks and reads them through their ``src_dir``."""
    return File(rel, src_dir=str(ROOT), dest_dir=config.site_dir, use_directory_urls=config.use_directory_urls)


@event_priority(100)  # before mkdocs-jupyter's on_files, which turns the notebooks into pages
def on_files(files: Files, config) -> Files:
    files.append(File.generated(config, CLI_PAGE, content=cli_markdown()))
    for path in sorted((ROOT / "results").rglob("*")):
        if path.is_file() and path.suffix in RESULT_SUFFIXES:
            files.append(_repository_file(path.relative_to(ROOT).as_posix(), config))
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        files.append(_repository_file(nb.relative_to(ROOT).as_posix(), config))
    return files
